# Tests of puttkin-cli as a script uses it: run the real program, check exit codes and output.
add_executable(puttkin_cli_tests cli_runner.h test_cli_analyze.cpp test_cli_inspect.cpp)
target_include_directories(puttkin_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(puttkin_cli_tests PRIVATE
  PUTTKIN_CLI_PATH="$<TARGET_FILE:puttkin-cli>"
  PUTTKIN_SAMPLE_SESSION_DIR="${PUTTKIN_SAMPLE_SESSION_DIR}"
  PUTTKIN_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
  PUTTKIN_EXTERNAL_DATA_DIR="${PUTTKIN_EXTERNAL_DATA_DIR}")
target_link_libraries(puttkin_cli_tests PRIVATE puttkin_core nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
# `report` exists only with the GUI; Qt5::Gui decodes the pages pdftoppm renders (QImage).
if(PUTTKIN_BUILD_GUI)
  target_sources(puttkin_cli_tests PRIVATE test_cli_report.cpp)
  target_link_libraries(puttkin_cli_tests PRIVATE Qt5::Gui)
  find_program(PUTTKIN_READELF readelf REQUIRED)
  add_test(NAME cli.links_no_widgets
           COMMAND ${CMAKE_COMMAND} -DREADELF=${PUTTKIN_READELF} -DPROGRAM=$<TARGET_FILE:puttkin-cli>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_libraries.cmake)
  set_tests_properties(cli.links_no_widgets PROPERTIES LABELS cli)
endif()
add_dependencies(puttkin_cli_tests puttkin-cli sample_session)
gtest_discover_tests(puttkin_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
