# GUI tests: Qt Test driving the real main window under Xvfb (a real X server, so that the
# VTK view renders through Mesa's software OpenGL).
set(CMAKE_AUTOMOC ON)
# A Qt Test program of the ui library, from one source file.
function(puttkin_add_ui_test target source)
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE puttkin_ui Qt5::Test)
endfunction()

puttkin_add_ui_test(puttkin_ui_tests test_main_window.cpp)
target_compile_definitions(puttkin_ui_tests PRIVATE
  PUTTKIN_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
find_program(PUTTKIN_XVFB_RUN xvfb-run REQUIRED)
add_test(NAME ui.main_window
         COMMAND ${PUTTKIN_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                 $<TARGET_FILE:puttkin_ui_tests>)
# Alone: it measures event-loop stalls and cancel latency, which a parallel test would skew.
set_tests_properties(ui.main_window PROPERTIES LABELS ui TIMEOUT 300 RUN_SERIAL TRUE)

# The window's controllers and the document's edits, without the window (offscreen).
puttkin_add_ui_test(puttkin_ui_controller_tests test_controllers.cpp)
target_compile_definitions(puttkin_ui_controller_tests PRIVATE
  PUTTKIN_CLI_PATH="$<TARGET_FILE:puttkin-cli>")
add_dependencies(puttkin_ui_controller_tests puttkin-cli sample_session)
add_test(NAME ui.controllers COMMAND puttkin_ui_controller_tests)
set_tests_properties(ui.controllers PROPERTIES LABELS ui TIMEOUT 300
                     ENVIRONMENT QT_QPA_PLATFORM=offscreen)
