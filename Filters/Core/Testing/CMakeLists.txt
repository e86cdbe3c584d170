find_package(GTest REQUIRED)
add_executable(lpsCoreTests
  ConnectedSegmentsTest.cpp
  ContextSignatureTest.cpp
  CotangentLaplacianTest.cpp
  DistributedLaplacianPyramidTest.cpp
  GaussianOperatorTest.cpp
  GeodesicBallTest.cpp
  LabelSwopSegmentationTest.cpp
  LaplacianPyramidSignatureTest.cpp
  MeshFileCheckTest.cpp
  MeshTopologyTest.cpp
  MinimumCutTest.cpp
  OffFormatTest.cpp
  PolygonTriangulationTest.cpp
  SegFormatTest.cpp
  SegmentBoundariesTest.cpp
  SegmentationMetricsTest.cpp
  RayVisibilityTest.cpp
  RobustSignatureTest.cpp
  SpectralSignaturesTest.cpp
  TestMeshes.cpp
  ViewSphereTest.cpp)
find_package(Threads REQUIRED)
target_link_libraries(lpsCoreTests PRIVATE LaplacianPyramid::Core GTest::gtest_main Threads::Threads)
target_compile_definitions(lpsCoreTests PRIVATE LPS_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions"
  LPS_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")
include(GoogleTest)
gtest_discover_tests(lpsCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
