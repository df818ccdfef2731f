# Builds the Debian package from BUILD_DIR and checks that its contents list holds what a
# user needs: both programs, the desktop entry, the icon, the putter model and the sample session.
execute_process(COMMAND cpack -G DEB -B ${BUILD_DIR}/package-test
                WORKING_DIRECTORY ${BUILD_DIR} RESULT_VARIABLE status OUTPUT_VARIABLE log
                ERROR_VARIABLE log)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cpack failed:\n${log}")
endif()
file(GLOB debs ${BUILD_DIR}/package-test/*.deb)
list(LENGTH debs count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one .deb in ${BUILD_DIR}/package-test, found: ${debs}")
endif()
execute_process(COMMAND dpkg-deb --contents ${debs} OUTPUT_VARIABLE contents RESULT_VARIABLE status)
execute_process(COMMAND dpkg-deb --field ${debs} Package Depends OUTPUT_VARIABLE fields)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "dpkg-deb --contents failed on ${debs}")
endif()
foreach(expected
    "./usr/bin/puttkin" "./usr/bin/puttkin-cli"
    "./usr/share/applications/puttkin.desktop"
    "./usr/share/icons/hicolor/scalable/apps/puttkin.svg"
    "./usr/share/puttkin/samples/session/session.json"
    "./usr/share/puttkin/models/blade_putter.json")
  string(FIND "${contents}" " ${expected}\n" position)
  if(position EQUAL -1)
    message(FATAL_ERROR "package lacks ${expected}; contents:\n${contents}")
  endif()
endforeach()
if(NOT fields MATCHES "Depends: .*libqt5widgets5")
  message(FATAL_ERROR "package Depends lacks the Qt runtime (shlibdeps not run?):\n${fields}")
endif()
message(STATUS "package ${debs} holds the programs, desktop entry, icon, model and sample session")
