# Install and reuse: the installed tree serves a downstream CMake project, the tool, Python and ParaView; the .deb
# carries the same and declares its dependencies. Copies and packs files only (about a minute each).
set(lps_install_python "${LPS_SYSTEM_PYTHON}")
set(lps_install_pvpython "")
if (LPS_WITH_PARAVIEW)
  set(lps_install_pvpython "${LPS_PVPYTHON}")
endif ()
add_test(NAME install.downstream_find_package
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh" "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/install" "${lps_install_python}" ${lps_install_pvpython})
set_tests_properties(install.downstream_find_package PROPERTIES
  PASS_REGULAR_EXPRESSION "mean edge length = 1.41421.*install test ok" TIMEOUT 300)

find_program(LPS_DPKG_DEB NAMES dpkg-deb)
find_program(LPS_DPKG_SHLIBDEPS NAMES dpkg-shlibdeps)
if (LPS_DPKG_DEB AND LPS_DPKG_SHLIBDEPS)
  add_test(NAME install.debian_package
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh" "${CMAKE_CPACK_COMMAND}" "${CMAKE_BINARY_DIR}"
            "${CMAKE_BINARY_DIR}/Testing/Temporary/deb" "${lps_install_python}")
  set_tests_properties(install.debian_package PROPERTIES
    PASS_REGULAR_EXPRESSION "lps ${PROJECT_VERSION}.*deb test ok" TIMEOUT 300)
endif ()
