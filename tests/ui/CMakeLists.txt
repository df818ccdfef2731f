# GUI tests: Qt Test driving the real main window under Xvfb (a real X server, so that the
# VTK view renders through Mesa's software OpenGL).
set(CMAKE_AUTOMOC ON)
add_executable(puttkin_ui_tests test_main_window.cpp)
target_include_directories(puttkin_ui_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_ui_tests PRIVATE puttkin_ui Qt5::Test)
target_compile_definitions(puttkin_ui_tests PRIVATE
  PUTTKIN_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
find_program(PUTTKIN_XVFB_RUN xvfb-run REQUIRED)
add_test(NAME ui.main_window
         COMMAND ${PUTTKIN_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                 $<TARGET_FILE:puttkin_ui_tests>)
# Alone: it measures event-loop stalls and cancel latency, which a parallel test would skew.
set_tests_properties(ui.main_window PROPERTIES LABELS ui TIMEOUT 300 RUN_SERIAL TRUE)
