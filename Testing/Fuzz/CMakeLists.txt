# The OFF parser's libFuzzer target: configured only with clang and LPS_FUZZ=ON (see `make fuzz`).
add_executable(lps-fuzz-off FuzzOffParser.cxx "${PROJECT_SOURCE_DIR}/Algorithms/OffFormat.cxx")
target_include_directories(lps-fuzz-off PRIVATE "${PROJECT_SOURCE_DIR}/Algorithms")
target_compile_options(lps-fuzz-off PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(lps-fuzz-off PRIVATE -fsanitize=fuzzer,address,undefined)

# The PLY and STL checks that guard VTK's readers (Algorithms/MeshFileCheck): make fuzz runs both targets.
add_executable(lps-fuzz-mesh-header FuzzMeshFileCheck.cxx "${PROJECT_SOURCE_DIR}/Algorithms/MeshFileCheck.cxx")
target_include_directories(lps-fuzz-mesh-header PRIVATE "${PROJECT_SOURCE_DIR}/Algorithms")
target_compile_options(lps-fuzz-mesh-header PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(lps-fuzz-mesh-header PRIVATE -fsanitize=fuzzer,address,undefined)
