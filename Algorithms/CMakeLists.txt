# The algorithms in plain C++17 + Eigen (namespace lps): no VTK types, unit-tested on their own.
add_library(LaplacianPyramidCore STATIC
  Base64.cxx
  BlockedLdltSolve.cxx
  BoxUnion.cxx
  AlgebraicMultigrid.cxx
  ChebyshevHeatLadder.cxx
  ChiSquareMatching.cxx
  CoarseHeatSpace.cxx
  Communicator.cxx
  ConnectedSegments.cxx
  ContextSignature.cxx
  CotangentLaplacian.cxx
  DistributedSegmentation.cxx
  DistributedSurface.cxx
  DistributedVisibility.cxx
  FaceDualGraph.cxx
  FaultAhead.cxx
  GaussianOperator.cxx
  GatheredSurface.cxx
  GeodesicBall.cxx
  HoleCaps.cxx
  Handedness.cxx
  IdBufferVisibility.cxx
  LabelSwopSegmentation.cxx
  LaplaceBeltrami.cxx
  LaplacianPyramidSignature.cxx
  LimbRegions.cxx
  MeshFileCheck.cxx
  MeshTopology.cxx
  MinimumCut.cxx
  OffFormat.cxx
  PolygonTriangulation.cxx
  RayVisibility.cxx
  RobustSignature.cxx
  SeedViews.cxx
  SegFormat.cxx
  SegmentBoundaries.cxx
  SegmentFinishing.cxx
  SignatureCost.cxx
  SegmentationMetrics.cxx
  SpectralSignatures.cxx
  ViewSphere.cxx
  WorkerPool.cxx)
add_library(LaplacianPyramid::Core ALIAS LaplacianPyramidCore)
target_include_directories(LaplacianPyramidCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/LaplacianPyramid/Core>")
find_package(Spectra 1.0 REQUIRED) # header-only; Debian libspectra-dev
# Spectra is used in the .cpp files only: users of the installed library need not have it.
find_package(Threads REQUIRED)
target_link_libraries(LaplacianPyramidCore PUBLIC Eigen3::Eigen Threads::Threads PRIVATE $<BUILD_INTERFACE:Spectra::Spectra>)
target_compile_features(LaplacianPyramidCore PUBLIC cxx_std_17)
set_target_properties(LaplacianPyramidCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(LaplacianPyramidCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

# Installed too (LaplacianPyramid::Core, static): the VTK-free algorithms for C++ users; needs Eigen's headers.
set_target_properties(LaplacianPyramidCore PROPERTIES EXPORT_NAME Core)
install(TARGETS LaplacianPyramidCore EXPORT LaplacianPyramid
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
file(GLOB lps_core_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
install(FILES ${lps_core_headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/LaplacianPyramid/Core"
  COMPONENT development)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
