# Benchmarks with their baselines (issues 2, 5 and 7, "Speed"). Not part of ctest: run
# bench/run-benchmarks, which times the baseline against the emotionize executable.
add_executable(bvh_parse_baseline bvh_parse_baseline.cpp)
add_executable(without_huge_pages without_huge_pages.cpp)
# Issue 18: Assimp alone importing an FBX, as the FBX reader asks it to (bench/run-fbx-benchmark).
add_executable(assimp_import_baseline assimp_import_baseline.cpp
  "${PROJECT_SOURCE_DIR}/src/cli/allocator_tuning.cpp")
target_include_directories(assimp_import_baseline PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(assimp_import_baseline PRIVATE assimp::assimp)
# Issue 19: the library's in-memory path in clips per second, the CLI's one-file time beside it
# (bench/README.md). Links the public library only.
find_package(benchmark REQUIRED)
add_executable(api_benchmark api_benchmark.cpp)
target_link_libraries(api_benchmark PRIVATE emotionize::emotionize benchmark::benchmark)
target_compile_definitions(api_benchmark PRIVATE
  EMOTIONIZE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOTIONIZE_BINARY="$<TARGET_FILE:emotionize>")
add_dependencies(api_benchmark emotionize)
