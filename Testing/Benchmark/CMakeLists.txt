# lps-benchmark: timings of the filters on generated and given meshes (not part of CTest beyond a smoke run).
add_executable(lps-benchmark lpsBenchmark.cxx GeneratedMeshes.cxx)
target_link_libraries(lps-benchmark PRIVATE
  LaplacianPyramid::Filters LaplacianPyramid::BestView LaplacianPyramid::Core VTK::CommonCore VTK::CommonDataModel)
