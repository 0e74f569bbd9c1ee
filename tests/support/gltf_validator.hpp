#pragma once
// Runs the Khronos glTF-Validator (scripts/validate-gltf.mjs, on node with the npm package
// gltf-validator from `npm ci`) on files, for tests. One node process checks a whole list.
//
// A report with a non-empty `failure` means the validator could not run at all (node or the
// npm package missing, unreadable output); tests should fail with that message rather than
// skip, since the set-up installs both.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_paths.hpp"

namespace emotionize::test {

struct ValidatorMessage {
  std::string code;
  int severity = 0; // 0 error, 1 warning, 2 info, 3 hint
  std::string pointer;
  std::string message;
};

struct ValidatorReport {
  std::filesystem::path path;
  int errors = 0;
  int warnings = 0;
  int infos = 0;
  int hints = 0;
  std::vector<ValidatorMessage> messages;
  std::string failure; // why the validator could not run; empty when it ran

  // "CODE at /pointer" for every error and warning, the form tests compare input and output by.
  [[nodiscard]] std::set<std::string> problems() const {
    std::set<std::string> out;
    for (const ValidatorMessage& m : messages) {
      if (m.severity <= 1) {
        out.insert(m.code + " at " + m.pointer);
      }
    }
    return out;
  }
  // Up to `limit` errors and warnings, one per line, for a test's failure message.
  [[nodiscard]] std::string summary(size_t limit = 10) const {
    std::string out = path.string() + ": " + std::to_string(errors) + " errors, " +
                      std::to_string(warnings) + " warnings";
    size_t shown = 0;
    for (const ValidatorMessage& m : messages) {
      if (m.severity <= 1 && shown++ < limit) {
        out += "\n  " + m.code + " " + m.pointer + ": " + m.message;
      }
    }
    return out;
  }
};

namespace detail {

inline std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

inline std::string missingToolMessage() {
  const std::filesystem::path package = sourceDir() / "node_modules" / "gltf-validator";
  if (std::system("command -v node > /dev/null 2>&1") != 0) {
    return "node is not installed; install Node.js and run `npm ci` in " + sourceDir().string();
  }
  if (!std::filesystem::exists(package)) {
    return "the npm package gltf-validator is missing (" + package.string() +
           "); run `npm ci` in " + sourceDir().string();
  }
  return "";
}

} // namespace detail

inline std::vector<ValidatorReport>
validateGltfFiles(const std::vector<std::filesystem::path>& files) {
  std::vector<ValidatorReport> reports(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    reports[i].path = files[i];
  }
  auto failAll = [&](const std::string& why) {
    for (ValidatorReport& report : reports) {
      report.failure = why;
    }
    return reports;
  };
  if (const std::string missing = detail::missingToolMessage(); !missing.empty()) {
    return failAll(missing);
  }
  std::string command =
      "node " + detail::shellQuote((sourceDir() / "scripts" / "validate-gltf.mjs").string());
  for (const std::filesystem::path& file : files) {
    command += " " + detail::shellQuote(file.string());
  }
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return failAll("cannot start: " + command);
  }
  std::string output;
  char chunk[65536];
  size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, pipe)) > 0) {
    output.append(chunk, n);
  }
  const int status = ::pclose(pipe);
  const nlohmann::json document = nlohmann::json::parse(output, nullptr, false);
  if (status != 0 || document.is_discarded() || !document.contains("files") ||
      document["files"].size() != files.size()) {
    return failAll("validate-gltf.mjs failed (status " + std::to_string(status) + "): " + output);
  }
  for (size_t i = 0; i < files.size(); ++i) {
    const nlohmann::json& file = document["files"][i];
    ValidatorReport& report = reports[i];
    report.errors = file.value("errors", 0);
    report.warnings = file.value("warnings", 0);
    report.infos = file.value("infos", 0);
    report.hints = file.value("hints", 0);
    for (const nlohmann::json& m : file["messages"]) {
      report.messages.push_back({m.value("code", ""), m.value("severity", 0),
                                 m.value("pointer", ""), m.value("message", "")});
    }
  }
  return reports;
}

inline ValidatorReport validateGltfFile(const std::filesystem::path& file) {
  return validateGltfFiles({file}).front();
}

} // namespace emotionize::test
