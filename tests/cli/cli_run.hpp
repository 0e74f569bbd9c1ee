#pragma once
// Runs the real emotionize executable for CLI tests: a shell command line with the binary in
// front, standard output and error captured to files, the exit code decoded. Each test gets a
// fresh scratch folder under the system temp dir, removed afterwards.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_config.hpp"

namespace emotionize::test {

struct CliResult {
  int exit_code = -1; // -1 when the process did not exit normally
  std::string out;
  std::string err;
};

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

// `arguments` is shell text appended after the binary (quote paths with quoted()).
inline CliResult runEmotionize(const std::string& arguments, const std::filesystem::path& scratch,
                               const std::string& stdinText = "") {
  const auto in = scratch / ".stdin";
  const auto out = scratch / ".stdout";
  const auto err = scratch / ".stderr";
  std::ofstream(in) << stdinText;
  const std::string command = std::string("'") + EMOTIONIZE_BINARY + "' " + arguments + " < " +
                              quoted(in) + " > " + quoted(out) + " 2> " + quoted(err);
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readText(out);
  result.err = readText(err);
  std::filesystem::remove(in);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

// A fresh, empty folder per test, named after it.
class ScratchTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = std::filesystem::temp_directory_path() /
               (std::string("emotionize-cli-") + info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(scratch_);
    std::filesystem::create_directories(scratch_);
  }
  void TearDown() override { std::filesystem::remove_all(scratch_); }

  CliResult run(const std::string& arguments, const std::string& stdinText = "") {
    return runEmotionize(arguments, scratch_, stdinText);
  }

  std::filesystem::path scratch_;
};

// The files directly in a folder, by name (no hidden ones unless asked).
inline std::vector<std::string> fileNames(const std::filesystem::path& folder,
                                          bool withHidden = false) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(folder)) {
    return names;
  }
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (withHidden || name.front() != '.') {
      names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace emotionize::test
