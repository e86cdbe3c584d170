# The algorithms in plain C++17 + Eigen (namespace lps): no VTK types, unit-tested on their own.
add_library(LaplacianPyramidCore STATIC
  ChiSquareMatching.cpp
  ContextSignature.cpp
  CotangentLaplacian.cpp
  GaussianOperator.cpp
  LabelSwopSegmentation.cpp
  LaplaceBeltrami.cpp
  LaplacianPyramidSignature.cpp
  MeshTopology.cpp
  OffFormat.cpp
  PolygonTriangulation.cpp
  SegFormat.cpp
  SegmentationMetrics.cpp
  RayVisibility.cpp
  SpectralSignatures.cpp
  ViewSphere.cpp)
add_library(LaplacianPyramid::Core ALIAS LaplacianPyramidCore)
target_include_directories(LaplacianPyramidCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
find_package(Spectra 1.0 REQUIRED) # header-only; Debian libspectra-dev
target_link_libraries(LaplacianPyramidCore PUBLIC Eigen3::Eigen PRIVATE Spectra::Spectra)
target_compile_features(LaplacianPyramidCore PUBLIC cxx_std_17)
set_target_properties(LaplacianPyramidCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(LaplacianPyramidCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
