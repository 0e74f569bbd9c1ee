// The layering check (scripts/check-layering, run by .ci/run): passes on this checkout and
// fails, naming the file, the line and the header, on a deliberately upward include in a copy.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_run.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace emotionize {
namespace {

namespace fs = std::filesystem;
using test::quoted;

test::CommandResult checkLayering(const fs::path& root) {
  return test::runCommand(quoted(test::sourceDir() / "scripts/check-layering") + " " +
                          quoted(root));
}

class Layering : public test::ScratchTest {};

TEST_F(Layering, ThisCheckoutHasNoUpwardInclude) {
  const test::CommandResult checked = checkLayering(test::sourceDir());
  EXPECT_EQ(checked.exit_code, 0) << checked.output;
  EXPECT_NE(checked.output.find("no upward include"), std::string::npos) << checked.output;
}

TEST_F(Layering, AnUpwardIncludeFailsNamingFileLineAndHeader) {
  // A copy of the layers and the sources, with core including the report (pipeline).
  fs::copy_file(test::sourceDir() / "CMakeLists.txt", scratch_ / "CMakeLists.txt");
  fs::copy(test::sourceDir() / "src", scratch_ / "src", fs::copy_options::recursive);
  EXPECT_EQ(checkLayering(scratch_).exit_code, 0) << "the copy itself is clean";
  const fs::path clip = scratch_ / "src/core/clip.hpp";
  int lines = 0;
  {
    std::ifstream in(clip);
    for (std::string line; std::getline(in, line);) {
      ++lines;
    }
  }
  std::ofstream(clip, std::ios::app) << "#include \"pipeline/report.hpp\"\n";
  // Downward and library includes stay allowed.
  std::ofstream(scratch_ / "src/modify/extra.cpp")
      << "#include <vector>\n#include \"core/clip.hpp\"\n#include \"segment/segmentation.hpp\"\n";

  const test::CommandResult checked = checkLayering(scratch_);
  EXPECT_EQ(checked.exit_code, 1) << checked.output;
  EXPECT_NE(checked.output.find("src/core/clip.hpp:" + std::to_string(lines + 1) +
                                ": core includes \"pipeline/report.hpp\""),
            std::string::npos)
      << checked.output;
  EXPECT_EQ(checked.output.find("extra.cpp"), std::string::npos) << checked.output;
}

TEST_F(Layering, TheExecutableIncludesThePublicApiOnly) {
  fs::copy_file(test::sourceDir() / "CMakeLists.txt", scratch_ / "CMakeLists.txt");
  fs::copy(test::sourceDir() / "src", scratch_ / "src", fs::copy_options::recursive);
  const fs::path main = scratch_ / "src/cli/main.cpp";
  std::ofstream(main, std::ios::app) << "#include <emotionize/motion.hpp>\n"
                                     << "#include \"cli/logging.hpp\"\n";
  EXPECT_EQ(checkLayering(scratch_).exit_code, 0) << "the API and cli/'s own headers are fine";
  std::ofstream(main, std::ios::app) << "#include \"io/motion_reader.hpp\"\n";
  const test::CommandResult checked = checkLayering(scratch_);
  EXPECT_EQ(checked.exit_code, 1) << checked.output;
  EXPECT_NE(checked.output.find("src/cli/main.cpp:"), std::string::npos) << checked.output;
  EXPECT_NE(checked.output.find("the executable includes \"io/motion_reader.hpp\""),
            std::string::npos)
      << checked.output;
}

} // namespace
} // namespace emotionize
