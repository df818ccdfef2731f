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
  resources.cpp
  resources.h
  simulate_command.cpp
)
target_compile_definitions(puttkin-cli PRIVATE
  PUTTKIN_SOURCE_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(puttkin-cli PRIVATE puttkin_core)
puttkin_set_warnings(puttkin-cli)
install(TARGETS puttkin-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT application)
