# A project outside the tree, as a user would write it: the installed package and nothing else of ours.
cmake_minimum_required(VERSION 3.16)
project(LaplacianPyramidDownstream LANGUAGES C CXX) # C: ParaView's FindHDF5, found through our package

find_package(LaplacianPyramid 0.1 REQUIRED)
add_executable(lps-downstream main.cxx)
target_link_libraries(lps-downstream PRIVATE LaplacianPyramid::Filters LaplacianPyramid::Core)
target_compile_features(lps-downstream PRIVATE cxx_std_17)
