# Benchmarks with their baselines (issue 2, "Speed"). Not part of ctest: run
# bench/convert_vs_baseline.sh, which times the baseline against the emotionize executable.
add_executable(bvh_parse_baseline bvh_parse_baseline.cpp)
