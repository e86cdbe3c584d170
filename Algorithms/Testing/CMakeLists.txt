find_package(GTest REQUIRED)
add_executable(lpsCoreTests
  SyntheticMeshes.cxx
  ThreadProcesses.cxx
  TrianglePieces.cxx
  TestAlgebraicMultigrid.cxx
  TestBase64.cxx
  TestBase64FileOutput.cxx
  TestBlockedLdltSolve.cxx
  TestBoxUnion.cxx
  TestChebyshevHeatLadder.cxx
  TestCoarseHeatSpace.cxx
  TestConnectedSegments.cxx
  TestContextSignature.cxx
  TestCotangentLaplacian.cxx
  TestFaceDualGraph.cxx
  TestFaultAhead.cxx
  TestDistributedLaplacianPyramid.cxx
  TestDistributedSurface.cxx
  TestDistributedVisibility.cxx
  TestGaussianOperator.cxx
  TestGeodesicBall.cxx
  TestHandedness.cxx
  TestIdBufferVisibility.cxx
  TestLabelSwopSegmentation.cxx
  TestLargeBuffer.cxx
  TestLaplacianPyramidSignature.cxx
  TestLimbRegions.cxx
  TestMeshFileCheck.cxx
  TestMeshTopology.cxx
  TestMessageReader.cxx
  TestMinimumCut.cxx
  TestOffFormat.cxx
  TestPolygonTriangulation.cxx
  TestRayVisibility.cxx
  TestHoleCaps.cxx
  TestRobustSignature.cxx
  TestSeedViews.cxx
  TestSegFormat.cxx
  TestSegmentBoundaries.cxx
  TestScratchPool.cxx
  TestSegmentationMetrics.cxx
  TestSignatureCost.cxx
  TestSpectralSignatures.cxx
  TestViewSphere.cxx
  TestWorkerPool.cxx)
find_package(Threads REQUIRED)
target_link_libraries(lpsCoreTests PRIVATE LaplacianPyramid::Core GTest::gtest_main Threads::Threads)
target_compile_definitions(lpsCoreTests PRIVATE LPS_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions"
  LPS_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data" LPS_TEST_TEMP="${CMAKE_BINARY_DIR}/Testing/Temporary")
include(GoogleTest)
gtest_discover_tests(lpsCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
