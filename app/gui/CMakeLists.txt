add_executable(puttkin main.cpp)
target_link_libraries(puttkin PRIVATE puttkin_ui)
puttkin_set_warnings(puttkin)
install(TARGETS puttkin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT application)
