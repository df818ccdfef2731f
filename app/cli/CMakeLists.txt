add_executable(puttkin-cli
  commands.h
  inspect_command.cpp
  main.cpp
  options.cpp
  options.h
)
target_link_libraries(puttkin-cli PRIVATE puttkin_core)
puttkin_set_warnings(puttkin-cli)
install(TARGETS puttkin-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT application)
