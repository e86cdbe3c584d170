# Optional peer for the segmentation evaluation: CGAL's shape-diameter-function (SDF) segmentation, the "Shape
# diameter" method of the Princeton benchmark's comparisons. A standalone project (make compare-cgal), so that the
# product never depends on CGAL.
cmake_minimum_required(VERSION 3.16)
project(LaplacianPyramidCGALComparison CXX)
set(CMAKE_CXX_STANDARD 17)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif ()
find_package(CGAL REQUIRED) # Debian libcgal-dev
add_executable(cgal-sdf-segment cgal_sdf_segment.cxx)
target_link_libraries(cgal-sdf-segment PRIVATE CGAL::CGAL)
