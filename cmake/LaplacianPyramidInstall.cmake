# What `cmake --install` adds beyond the targets' own install rules, and the Debian package.
#
#   cmake --install build --prefix P   P/bin/lps, P/lib/libvtkLaplacianPyramid{Filters,BestView}.so*,
#                                      P/include/LaplacianPyramid,
#                                      P/lib/cmake/LaplacianPyramid (find_package), P/lib/python3/dist-packages/lps,
#                                      P/lib/paraview-5.11/plugins/{LaplacianPyramid/,LaplacianPyramid.plugins.xml}
#   cd build && cpack -G DEB           laplacianpyramid_<version>-1_<arch>.deb, the same tree under /usr
include(CMakePackageConfigHelpers)

set(lps_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/LaplacianPyramid") # as vtk_module_build's CMAKE_DESTINATION
if (LPS_WITH_PARAVIEW)
  set(LPS_PLUGIN_DESTINATION
    "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
else ()
  set(LPS_PLUGIN_DESTINATION "")
endif ()
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/LaplacianPyramidConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/LaplacianPyramidConfig.cmake"
  INSTALL_DESTINATION "${lps_cmake_destination}"
  PATH_VARS LPS_PYTHON_DESTINATION LPS_PLUGIN_DESTINATION)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/CMakeFiles/LaplacianPyramidConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion) # 0.x: a minor release may break the API
install(FILES
    "${CMAKE_BINARY_DIR}/CMakeFiles/LaplacianPyramidConfig.cmake"
    "${CMAKE_BINARY_DIR}/CMakeFiles/LaplacianPyramidConfigVersion.cmake"
  DESTINATION "${lps_cmake_destination}" COMPONENT development)

# One Debian package with everything (the library is private to this project, so no -dev split). Its layout is the
# one of the build's prefix: configure with -DCMAKE_INSTALL_PREFIX=/usr and the libraries and the plugin go to
# /usr/lib/<multiarch>, next to ParaView's own plugins; with the default prefix they go to /usr/lib. The Python
# package is in /usr/lib/python3/dist-packages either way.
set(LPS_PACKAGE_CONTACT "LaplacianPyramid developers <lps-dev@localhost>" CACHE STRING "Maintainer of the .deb")
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "laplacianpyramid")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "${LPS_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D Laplacian Pyramid Signature for triangle meshes (VTK, ParaView)")
set(CPACK_PACKAGE_DESCRIPTION "VTK filters for the 3D Laplacian Pyramid Signature and related spectral
signatures, correspondence, best views and segmentation; the ParaView plugin,
the Python package lps and the command-line tool lps.")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_PACKAGE_RELEASE "1")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
# dpkg-shlibdeps turns the ELF files' NEEDED entries into Depends: libc6, libstdc++6 and paraview, pinned to the
# 5.11 series by its shlibs file (ParaView's VTK is in that package), or libvtk9.1 in a plain-VTK build.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(lps_deb_depends "")
if (LPS_WITH_PARAVIEW)
  set(lps_deb_python "python3-paraview (>= ${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR})")
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview-dev, libeigen3-dev")
else ()
  set(lps_deb_python "python3-vtk9")
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libvtk9-dev, libeigen3-dev")
endif ()
if (LPS_PYTHON_ENABLED)
  # The extension module is built for this Python's ABI, and imports vtkmodules from the VTK it was built with.
  math(EXPR lps_python_next "${Python3_VERSION_MINOR} + 1")
  list(APPEND lps_deb_depends "${lps_deb_python}"
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})"
    "python3 (<< ${Python3_VERSION_MAJOR}.${lps_python_next})")
endif ()
list(JOIN lps_deb_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
include(CPack)
