add_executable(puttkin-cli
  analysis_options.cpp
  analysis_options.h
  analyze_command.cpp
  batch_command.cpp
  commands.h
  inspect_command.cpp
  main.cpp
  options.cpp
  options.h
  session_run.cpp
  session_run.h
  simulate_command.cpp
)
target_include_directories(puttkin-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin-cli PRIVATE puttkin_core)
# `report` paints its PDF with puttkin_report (QtGui only, on the offscreen platform when
# headless: no Widgets, Charts or VTK); a build without the GUI (the sanitizer preset) has no
# `report` command.
if(PUTTKIN_BUILD_GUI)
  target_sources(puttkin-cli PRIVATE report_command.cpp)
  target_link_libraries(puttkin-cli PRIVATE puttkin_report)
  target_compile_definitions(puttkin-cli PRIVATE PUTTKIN_CLI_WITH_REPORT=1)
endif()
puttkin_set_warnings(puttkin-cli)
install(TARGETS puttkin-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT application)
