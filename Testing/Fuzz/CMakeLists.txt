# The OFF parser's libFuzzer target: configured only with clang and LPS_FUZZ=ON (see `make fuzz`).
add_executable(lps-fuzz-off FuzzOffParser.cpp "${PROJECT_SOURCE_DIR}/Filters/Core/OffFormat.cpp")
target_include_directories(lps-fuzz-off PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
target_compile_options(lps-fuzz-off PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(lps-fuzz-off PRIVATE -fsanitize=fuzzer,address,undefined)

# The PLY and STL checks that guard VTK's readers (Filters/Core/MeshFileCheck): make fuzz runs both targets.
add_executable(lps-fuzz-mesh-header FuzzMeshFileCheck.cpp "${PROJECT_SOURCE_DIR}/Filters/Core/MeshFileCheck.cpp")
target_include_directories(lps-fuzz-mesh-header PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
target_compile_options(lps-fuzz-mesh-header PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(lps-fuzz-mesh-header PRIVATE -fsanitize=fuzzer,address,undefined)
