#pragma once
// emotionize public API: what a host may say about its character beyond the motion itself, the
// joint mapping (VRM role -> joint name, e.g. {"hips": "Hips"}) and per-animation settings
// (main end effector, period boundaries, effector targets). The formats are the README's
// mapping file and character file; both are strict (an unknown role, joint or key is an error
// naming it). A default Character says nothing: joints are mapped from names and structure.
//
// Immutable and cheap to copy; safe to share between threads.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <emotionize/result.hpp>

namespace emotionize::api {

namespace detail {
struct Access;
} // namespace detail

class Character {
public:
  Character(); // no mapping, no settings

  struct Impl; // opaque: defined inside the library

private:
  std::shared_ptr<const Impl> impl_;
  friend struct detail::Access;
};

// Either path may be empty. With both, the mapping file's mapping replaces the character
// file's (as the command line's --map and --character).
[[nodiscard]] Result<Character> loadCharacter(const std::filesystem::path& characterFile,
                                              const std::filesystem::path& mapFile = {});

// A character file's JSON text; `name` names it in errors.
[[nodiscard]] Result<Character> parseCharacter(std::string_view json, const std::string& name);

} // namespace emotionize::api
