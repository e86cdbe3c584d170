cmake_minimum_required(VERSION 3.16)
project(LaplacianPyramid VERSION 0.1.0 LANGUAGES C CXX) # C: ParaView's FindHDF5 try-compiles C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

include(CTest)

option(LPS_WITH_PARAVIEW "Build the ParaView plugin against the ParaView SDK (else: plain VTK, no plugin)" ON)
option(LPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (make test-sanitize)" OFF)
if (LPS_SANITIZE)
  # -UNDEBUG: the sanitizer build also checks the asserts (ours and Eigen's), which the release build compiles out.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -UNDEBUG)
  add_link_options(-fsanitize=address,undefined)
endif ()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(lps_vtk_components CommonCore CommonDataModel CommonExecutionModel CommonMisc ParallelCore
  IOCore IOXML IOLegacy IOPLY IOGeometry FiltersCore FiltersSources
  IOImage RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  ChartsCore ViewsContext2D RenderingContextOpenGL2)
if (LPS_WITH_PARAVIEW)
  find_package(ParaView 5.10 REQUIRED)
  # ParaView's VTK: its vtk_module_* functions and VTK:: targets come with ParaView's package.
  set(LPS_PYTHON_ENABLED "${PARAVIEW_USE_PYTHON}")
else ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${lps_vtk_components} OPTIONAL_COMPONENTS Python WrappingPythonCore)
  set(LPS_PYTHON_ENABLED "${VTK_WRAP_PYTHON}")
endif ()

add_subdirectory(Algorithms)

# The modules' tests (Filters/Testing, BestView/Testing) come with the modules, as VTK's do.
if (BUILD_TESTING)
  set(lps_module_tests ON)
else ()
  set(lps_module_tests OFF)
endif ()
vtk_module_scan(
  MODULE_FILES        "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module" "${CMAKE_CURRENT_SOURCE_DIR}/BestView/vtk.module"
  REQUEST_MODULES     LaplacianPyramid::Filters LaplacianPyramid::BestView
  PROVIDES_MODULES    lps_modules
  ENABLE_TESTS        "${lps_module_tests}")
vtk_module_build(
  MODULES             ${lps_modules}
  INSTALL_EXPORT      LaplacianPyramid
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/LaplacianPyramid"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/LaplacianPyramid"
  VERSION             "${PROJECT_VERSION}")

# Python: the package `lps`, importable next to vtkmodules (PYTHONPATH=build/lib/python3/dist-packages). Not under
# the multiarch libdir: with the prefix /usr this is Debian's site directory of /usr/bin/python3.
set(LPS_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING "Python package directory, relative to the prefix")
if (LPS_PYTHON_ENABLED)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  vtk_module_wrap_python(
    MODULES           ${lps_modules}
    TARGET            LaplacianPyramid::PythonModules
    PYTHON_PACKAGE    lps
    MODULE_DESTINATION "${LPS_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}" # an rpath from lps/ to the installed library
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/LaplacianPyramid"
    INSTALL_HEADERS   OFF
    BUILD_STATIC      OFF)
  configure_file(Filters/Python/__init__.py
    "${CMAKE_BINARY_DIR}/${LPS_PYTHON_DESTINATION}/lps/__init__.py" COPYONLY)
  install(FILES Filters/Python/__init__.py DESTINATION "${LPS_PYTHON_DESTINATION}/lps")
endif ()

if (LPS_WITH_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  lps_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    PLUGINS_FILE_NAME    "LaplacianPyramid.plugins.xml" # PV_PLUGIN_CONFIG_FILE=...: listed and loaded at start
    AUTOLOAD             LaplacianPyramid
    PLUGINS              ${lps_plugins})
  set(LPS_PLUGIN_FILE "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/LaplacianPyramid/LaplacianPyramid.so")
endif ()

add_subdirectory(Applications/lps)
include(cmake/LaplacianPyramidInstall.cmake) # find_package(LaplacianPyramid) and the Debian package (cpack -G DEB)
add_subdirectory(Testing/Benchmark)
option(LPS_FUZZ "Build the libFuzzer targets (clang only; make fuzz)" OFF)
if (LPS_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
