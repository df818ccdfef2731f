# core.layering: the layering of core (core/CMakeLists.txt) holds in the build. For every pair
# of layers it compiles a probe file with the usage requirements of the first (linked to
# puttkin_<layer>, as a file of that layer is) that includes a header of the second:
#  - one probe per layer includes a header of itself and of every layer it may use, and must
#    compile (the headers exist and the mechanism lets allowed includes through);
#  - one probe per forbidden pair includes a header of the upper layer and must fail, with
#    the compiler's "header not found" naming exactly that header.
# The probes are EXCLUDE_FROM_ALL targets; check_layering.cmake builds them.
get_property(layers GLOBAL PROPERTY PUTTKIN_CORE_LAYERS)
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probes)
set(allowed_targets "")
set(forbidden_cases "")
foreach(layer IN LISTS layers)
  get_property(reach GLOBAL PROPERTY PUTTKIN_CORE_LAYER_REACH_${layer})
  set(allowed_includes "")
  foreach(other IN LISTS layers)
    get_property(header GLOBAL PROPERTY PUTTKIN_CORE_LAYER_HEADER_${other})
    if(other IN_LIST reach)
      string(APPEND allowed_includes "#include \"${header}\"\n")
      continue()
    endif()
    set(name ${layer}_includes_${other})
    file(CONFIGURE OUTPUT ${probe_dir}/${name}.cpp
         CONTENT "// A file of core/${layer} including a header of core/${other}: must not compile.\n#include \"${header}\"\n")
    add_library(puttkin_layering_${name} OBJECT EXCLUDE_FROM_ALL ${probe_dir}/${name}.cpp)
    target_link_libraries(puttkin_layering_${name} PRIVATE puttkin_${layer})
    list(APPEND forbidden_cases "puttkin_layering_${name}|${name}.cpp|${header}")
  endforeach()
  file(CONFIGURE OUTPUT ${probe_dir}/${layer}_allowed.cpp
       CONTENT "// A file of core/${layer} including a header of every layer it may use.\n${allowed_includes}")
  add_library(puttkin_layering_${layer}_allowed OBJECT EXCLUDE_FROM_ALL
              ${probe_dir}/${layer}_allowed.cpp)
  target_link_libraries(puttkin_layering_${layer}_allowed PRIVATE puttkin_${layer})
  list(APPEND allowed_targets puttkin_layering_${layer}_allowed)
endforeach()

if(CMAKE_GENERATOR MATCHES "Ninja")
  set(keep_going -k 0)
else()
  set(keep_going -k)
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layering_cases.cmake CONTENT [=[
set(PUTTKIN_LAYERING_ALLOWED "@allowed_targets@")
set(PUTTKIN_LAYERING_FORBIDDEN "@forbidden_cases@")
set(PUTTKIN_LAYERING_KEEP_GOING "@keep_going@")
]=] @ONLY)
add_test(NAME core.layering
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCASES=${CMAKE_CURRENT_BINARY_DIR}/layering_cases.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
# It runs the build tool in this build tree, as the package test's cpack does: never both at once.
set_tests_properties(core.layering PROPERTIES LABELS core TIMEOUT 600 RESOURCE_LOCK build_tree)
