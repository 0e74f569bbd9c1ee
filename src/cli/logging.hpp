#pragma once
// Logging set-up for the executable (only main and the command actions call this; libraries
// just log through spdlog's default logger). Everything goes to standard error, so standard
// output stays free for what a command prints as its result.
// - text: "error: walk.bvh:14:9: expected a channel count" (level, then the message)
// - json: one object per line, {"time":"2026-01-01T12:00:00.000Z","level":"error",
//   "message":"..."}, for log collectors.
// quiet shows errors only; verbose adds debug lines (reader notes, per-stage details).

#include <optional>
#include <string>

namespace emotionize {

enum class LogFormat { text, json };
enum class Verbosity { quiet, normal, verbose };

// "text" or "json"; nothing for anything else.
[[nodiscard]] std::optional<LogFormat> parseLogFormat(const std::string& name);

void setupLogging(LogFormat format, Verbosity verbosity);

} // namespace emotionize
