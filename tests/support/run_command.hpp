#pragma once
// Runs a shell command for tests of the scripts and Node tools the project uses (the report's
// schema validator, the layering check): its standard output and error together, and its exit
// code (-1 when it did not exit normally).

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace emotionize::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

inline CommandResult runCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    return result;
  }
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    result.output += buffer.data();
  }
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

} // namespace emotionize::test
