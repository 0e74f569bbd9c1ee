#include "pipeline/input_list.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <string_view>
#include <system_error>

#include "core/bounded_file.hpp"
#include "core/file_identity.hpp"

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

Status addListText(std::string_view text, std::vector<fs::path>& out) {
  std::istringstream in{std::string(text)};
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
  return {};
}

// Standard input may be endless (`- < /dev/zero`): at most the list limit is read.
Status addListStream(std::istream& in, std::vector<fs::path>& out) {
  std::string text(kMaxConfigFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) {
    return Error{"<stdin>", "cannot read the input list"};
  }
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigFileBytes) {
    return Error{"<stdin>", "expected an input list of at most " +
                                std::to_string(kMaxConfigFileBytes) + " bytes, found more"};
  }
  return addListText(text, out);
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
  std::vector<fs::path> lists;
  for (const std::string& argument : arguments) {
    Status added;
    if (argument == "-") {
      added = addListStream(standardInput, named);
    } else if (argument.size() > 1 && argument.front() == '@') {
      const std::string listPath = argument.substr(1);
      Result<FileBytes> list = readBoundedFile(listPath, kMaxConfigFileBytes, "an input list");
      added = list ? addListText(list->text(), named) : Status(list.error());
      lists.emplace_back(listPath);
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
  list.lists = std::move(lists);
  std::map<std::string, fs::path> seen; // identity -> the spelling kept
  for (const fs::path& path : named) {
    auto [it, inserted] = seen.emplace(pathKey(path), path);
    if (inserted) {
      list.files.push_back(path);
    } else {
      list.skipped.push_back({it->second, "named more than once (as " + path.string() + ")"});
    }
  }
  return list;
}

} // namespace emotionize
