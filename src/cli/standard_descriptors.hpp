#pragma once
// Descriptors 0, 1 and 2 open at start, whatever the caller closed (`2>&-`).

namespace emotionize {

// Opens /dev/null on each of standard input, output and error that is closed. Otherwise the
// first file the run opens would get that number, and log lines (standard error) or printed
// tables (standard output) would land inside an output file. Call first thing in main().
void openClosedStandardDescriptors();

} // namespace emotionize
