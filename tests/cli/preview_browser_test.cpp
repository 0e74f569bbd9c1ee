// The player pages in a real browser: Debian's chromium, headless, started by
// scripts/check-preview-page.mjs (playwright-core) with a new empty profile, opens each
// {stem}.preview.html from disk (the conversions' pages and one that `emotionize preview
// REPORT.json` re-drew). Each must reach data-state "playing" with data-clips = its
// rows, log no console error, show a 3D view that is not blank, and move (two screenshots
// 0.8 s apart differ). Skipped with a message where chromium or playwright-core is absent, and
// in sanitizer builds (the page is the same; the browser's minute is spent once per CI run).

#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "support/test_paths.hpp"

namespace emotionize::test {
namespace {

namespace fs = std::filesystem;

TEST(PreviewBrowser, EveryPagePlaysInHeadlessChromium) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the browser test runs in the plain build only: the page does not depend on "
                  "how emotionize was built";
#endif
  if (!fs::exists("/usr/bin/chromium")) {
    GTEST_SKIP() << "chromium is not installed (/usr/bin/chromium); scripts/install-deps "
                    "installs it";
  }
  if (!fs::exists(sourceDir() / "node_modules" / "playwright-core")) {
    GTEST_SKIP() << "the npm package playwright-core is missing; run scripts/install-deps";
  }
  const fs::path scratch = fs::temp_directory_path() / "emotionize-preview-browser";
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  struct Case {
    fs::path input;
    std::string extra;
  };
  std::vector<Case> cases = {{sourceDir() / "samples" / "walk.bvh", ""},
                             {sourceDir() / "samples" / "wave.gltf", ""}};
  for (const auto& [shared, extra] :
       {std::pair{"bandai-namco/calibration/dataset-1_walk_normal_001.bvh", ""},
        std::pair{"gltf/RobotExpressive/RobotExpressive.glb", "--preview-clip Walking"}}) {
    if (fs::exists(sharedData(shared))) {
      cases.push_back({sharedData(shared), extra});
    } else {
      std::printf("shared data %s absent: its page is not opened\n", shared);
    }
  }
  std::string pages;
  for (const Case& c : cases) {
    const CliResult result =
        runEmotionize(quoted(c.input) + " --emotion sad,angry,happy --preview -q -o " +
                          quoted(scratch) + " " + c.extra,
                      scratch);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    pages += " " + quoted(scratch / (c.input.stem().string() + ".preview.html"));
  }
  // A page `emotionize preview REPORT.json` re-draws (the walk's, in a folder of its own).
  const fs::path redrawn = scratch / "redrawn";
  CliResult result = runEmotionize(quoted(sourceDir() / "samples" / "walk.bvh") +
                                       " --emotion sad,angry,happy -q -o " + quoted(redrawn),
                                   scratch);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = runEmotionize("preview " + quoted(redrawn / "walk.report.json"), scratch);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  pages += " " + quoted(redrawn / "walk.preview.html");
  const size_t pageCount = cases.size() + 1;
  const std::string command = "node " + quoted(sourceDir() / "scripts" / "check-preview-page.mjs") +
                              pages + " 2> " + quoted(scratch / "node.err");
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char chunk[4096];
  for (size_t n = 0; (n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0;) {
    output.append(chunk, n);
  }
  const int status = ::pclose(pipe);
  ASSERT_EQ(status, 0) << output << readText(scratch / "node.err");
  const nlohmann::json report = nlohmann::json::parse(output, nullptr, false);
  ASSERT_TRUE(report.contains("files")) << output;
  ASSERT_EQ(report["files"].size(), pageCount);
  for (const nlohmann::json& page : report["files"]) {
    const std::string path = page["path"];
    EXPECT_EQ(page["state"], "playing") << path << ": " << page["message"];
    EXPECT_EQ(page["clips"], 4) << path;
    EXPECT_TRUE(page["console_errors"].empty()) << path << ": " << page["console_errors"].dump();
    EXPECT_GT(page["inked_pixels"].get<int>(), 2000) << path;
    EXPECT_TRUE(page["screenshots_differ"].get<bool>()) << path;
  }
  fs::remove_all(scratch);
}

} // namespace
} // namespace emotionize::test
