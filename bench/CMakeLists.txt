# Benchmarks are added by the speed sections of the issues.
