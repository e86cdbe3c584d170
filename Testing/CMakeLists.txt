# The whole suite: core unit tests, VTK filter tests, Python, ParaView and image-regression tests.
add_subdirectory("${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx" "${CMAKE_BINARY_DIR}/Filters/Testing/Cxx")
