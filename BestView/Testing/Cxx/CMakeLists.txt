# vtkBestViewSelector renders offscreen: its tests need the X display, one at a time with the other X tests.
find_package(GTest REQUIRED)
add_executable(lpsBestViewTests TestBestViewSelector.cxx TestBestViewBadInputs.cxx)
target_link_libraries(lpsBestViewTests PRIVATE
  LaplacianPyramid::BestView LaplacianPyramid::Filters LaplacianPyramid::Core VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources
  VTK::FiltersCore GTest::gtest_main)
target_compile_definitions(lpsBestViewTests PRIVATE LPS_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data"
  LPS_TEST_TEMP="${CMAKE_BINARY_DIR}/Testing/Temporary")
target_include_directories(lpsBestViewTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx") # the bad-input cases
include(GoogleTest)
gtest_discover_tests(lpsBestViewTests TEST_PREFIX "filters." DISCOVERY_TIMEOUT 60
  PROPERTIES RESOURCE_LOCK x_display TIMEOUT 300)
