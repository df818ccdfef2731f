# Installation layout and the Debian package (cpack -G DEB, or the `package` target).
install(FILES puttkin.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
        COMPONENT application)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/puttkin.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT application)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME puttkin)
set(CPACK_PACKAGE_VENDOR "Puttkin")
set(CPACK_PACKAGE_CONTACT "Puttkin developers <dev@puttkin.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY puttkin)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_STRIP_FILES ON)
include(CPack)

if(PUTTKIN_BUILD_TESTS AND PUTTKIN_BUILD_GUI)
  add_test(NAME packaging.deb_contents
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.cmake)
  # cpack builds the preinstall target in this tree, as core.layering builds its probes.
  set_tests_properties(packaging.deb_contents PROPERTIES LABELS "packaging;slow" TIMEOUT 600
                       RESOURCE_LOCK build_tree)
endif()
