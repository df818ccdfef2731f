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
  report_command.cpp
  session_run.cpp
  session_run.h
  simulate_command.cpp
)
# puttkin_ui for the report's PDF painter (Qt Gui; run on the offscreen platform headless).
target_link_libraries(puttkin-cli PRIVATE puttkin_core puttkin_ui)
puttkin_set_warnings(puttkin-cli)
install(TARGETS puttkin-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT application)
