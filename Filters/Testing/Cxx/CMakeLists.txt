find_package(GTest REQUIRED)
add_executable(lpsFilterTests
  TestBadInputs.cxx
  TestFilterPipeline.cxx
  TestLabelSwopSegmentationFilter.cxx
  TestLaplacianPyramidSignatureFilter.cxx
  TestMeshConversion.cxx
  TestOFFMeshReader.cxx
  TestSignatureCurves.cxx
  TestSignatureMatcher.cxx
  TestRobustSignatureFilters.cxx
  TestSpectralSignatureFilters.cxx
  TestThreading.cxx
  TestFastXMLPolyDataWriter.cxx)
target_link_libraries(lpsFilterTests PRIVATE
  LaplacianPyramid::Filters LaplacianPyramid::Core VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources
  VTK::FiltersCore VTK::IOXML
  GTest::gtest_main)
target_compile_definitions(lpsFilterTests PRIVATE
  LPS_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data"
  LPS_TEST_TEMP="${CMAKE_BINARY_DIR}/Testing/Temporary")
include(GoogleTest)
gtest_discover_tests(lpsFilterTests TEST_PREFIX "filters." DISCOVERY_TIMEOUT 60)
