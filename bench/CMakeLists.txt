# Benchmarks with their baselines (issues 2, 5 and 7, "Speed"). Not part of ctest: run
# bench/run-benchmarks, which times the baseline against the emotionize executable.
add_executable(bvh_parse_baseline bvh_parse_baseline.cpp)
add_executable(without_huge_pages without_huge_pages.cpp)
