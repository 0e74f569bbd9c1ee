# Benchmarks with their baselines (issues 2, 5 and 7, "Speed"). Not part of ctest: run
# bench/run-benchmarks, which times the baseline against the emotionize executable.
add_executable(bvh_parse_baseline bvh_parse_baseline.cpp)
add_executable(without_huge_pages without_huge_pages.cpp)
# Issue 18: Assimp alone importing an FBX, as the FBX reader asks it to (bench/run-fbx-benchmark).
add_executable(assimp_import_baseline assimp_import_baseline.cpp
  "${PROJECT_SOURCE_DIR}/src/cli/allocator_tuning.cpp")
target_include_directories(assimp_import_baseline PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(assimp_import_baseline PRIVATE assimp::assimp)
