find_package(GTest REQUIRED)
add_executable(lpsCoreTests
  ContextSignatureTest.cpp
  CotangentLaplacianTest.cpp
  GaussianOperatorTest.cpp
  LabelSwopSegmentationTest.cpp
  LaplacianPyramidSignatureTest.cpp
  MeshTopologyTest.cpp
  OffFormatTest.cpp
  PolygonTriangulationTest.cpp
  SpectralSignaturesTest.cpp
  TestMeshes.cpp)
target_link_libraries(lpsCoreTests PRIVATE LaplacianPyramid::Core GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(lpsCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
