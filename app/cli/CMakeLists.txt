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
  simulate_command.cpp
)
target_link_libraries(puttkin-cli PRIVATE puttkin_core)
puttkin_set_warnings(puttkin-cli)
install(TARGETS puttkin-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT application)
