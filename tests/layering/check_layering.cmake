# Builds the layering probes of tests/layering/CMakeLists.txt in BUILD_DIR: the allowed ones
# must compile, each forbidden one must fail for its upper layer's header not being found.
include(${CASES})

execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --parallel 1 --target
                        ${PUTTKIN_LAYERING_ALLOWED}
                RESULT_VARIABLE status OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "a layer cannot include its own or an allowed layer's header:\n${log}")
endif()
list(LENGTH PUTTKIN_LAYERING_ALLOWED allowed_count)

set(targets "")
foreach(case IN LISTS PUTTKIN_LAYERING_FORBIDDEN)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 target)
  list(APPEND targets ${target})
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --parallel 1 --target ${targets}
                        -- ${PUTTKIN_LAYERING_KEEP_GOING}
                RESULT_VARIABLE status OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(status EQUAL 0)
  message(FATAL_ERROR "every upward include compiled: the layers are not enforced:\n${log}")
endif()
set(failures "")
foreach(case IN LISTS PUTTKIN_LAYERING_FORBIDDEN)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 1 probe)
  list(GET fields 2 header)
  string(REPLACE "." "\\." probe_pattern "${probe}")
  string(REPLACE "." "\\." header_pattern "${header}")
  # GCC: "p.cpp:2:10: fatal error: core/x/y.h: No such file or directory";
  # Clang: "p.cpp:2:10: fatal error: 'core/x/y.h' file not found".
  if(NOT log MATCHES "${probe_pattern}:[0-9]+:[0-9]+: fatal error: '?${header_pattern}'?:? (No such file or directory|file not found)")
    list(APPEND failures "${probe} (including ${header})")
  endif()
endforeach()
if(failures)
  list(JOIN failures "\n  " listed)
  message(FATAL_ERROR "upward includes that did not fail for the header being out of reach:\n  ${listed}\nbuild output:\n${log}")
endif()
list(LENGTH PUTTKIN_LAYERING_FORBIDDEN forbidden_count)
message(STATUS "${allowed_count} layers compile their allowed includes; "
               "${forbidden_count} upward includes fail to compile")
