#include "pipeline/input_list.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <system_error>

namespace emotionize {
namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Directory entries in sorted order; errors name the directory.
Status addDirectory(const fs::path& directory, std::vector<fs::path>& out) {
  std::error_code error;
  fs::recursive_directory_iterator it(directory, fs::directory_options::skip_permission_denied,
                                      error);
  for (; !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (it->is_regular_file(error) && hasMotionExtension(it->path())) {
      out.push_back(it->path());
    }
  }
  if (error) {
    return Error{directory.string(), "cannot list the directory: " + error.message()};
  }
  return {};
}

Status addArgument(const std::string& argument, std::vector<fs::path>& out) {
  std::error_code error;
  if (fs::is_directory(argument, error)) {
    return addDirectory(argument, out);
  }
  out.emplace_back(argument);
  return {};
}

Status addListStream(std::istream& in, const std::string& listName, std::vector<fs::path>& out) {
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    const auto last = line.find_last_not_of(" \t\r");
    if (Status added = addArgument(line.substr(first, last - first + 1), out); !added) {
      return added;
    }
  }
  if (in.bad()) {
    return Error{listName, "cannot read the input list"};
  }
  return {};
}

// The key under which two spellings of one file compare equal.
std::string identity(const fs::path& path) {
  std::error_code error;
  fs::path canonical = fs::weakly_canonical(path, error);
  return (error ? fs::absolute(path).lexically_normal() : canonical).generic_string();
}

} // namespace

bool hasMotionExtension(const fs::path& path) {
  const std::string extension = lowercase(path.extension().string());
  return extension == ".bvh" || extension == ".gltf" || extension == ".glb" ||
         extension == ".fbx" || extension == ".dae";
}

Result<InputList> collectInputs(const std::vector<std::string>& arguments,
                                std::istream& standardInput) {
  std::vector<fs::path> named;
  for (const std::string& argument : arguments) {
    Status added;
    if (argument == "-") {
      added = addListStream(standardInput, "<stdin>", named);
    } else if (argument.size() > 1 && argument.front() == '@') {
      const std::string listPath = argument.substr(1);
      std::ifstream list(listPath);
      added = list ? addListStream(list, listPath, named)
                   : Status(Error{listPath, "cannot open the input list"});
    } else {
      added = addArgument(argument, named);
    }
    if (!added) {
      return added.error();
    }
  }
  if (named.empty()) {
    return Error{"", "no input files (give files, directories, @list.txt or - for a list on "
                     "standard input)"};
  }

  std::sort(named.begin(), named.end());
  InputList list;
  std::map<std::string, fs::path> seen; // identity -> the spelling kept
  for (const fs::path& path : named) {
    auto [it, inserted] = seen.emplace(identity(path), path);
    if (inserted) {
      list.files.push_back(path);
    } else {
      list.skipped.push_back({it->second, "named more than once (as " + path.string() + ")"});
    }
  }
  return list;
}

} // namespace emotionize
