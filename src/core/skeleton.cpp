#include "core/skeleton.hpp"

#include <cassert>
#include <cmath>
#include <unordered_set>

namespace emotionize {

int Skeleton::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i) {
    if (names[i] == name) {
      return i;
    }
  }
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> out;
  for (int i = joint + 1; i < size(); ++i) {
    if (parents[i] == joint) {
      out.push_back(i);
    }
  }
  return out;
}

int Skeleton::add(std::string name, int parent, const Transform& restLocal) {
  assert(parent >= -1 && parent < size());
  names.push_back(std::move(name));
  parents.push_back(parent);
  rest.push_back(restLocal);
  return size() - 1;
}

std::optional<std::string> Skeleton::validate() const {
  if (parents.size() != names.size() || rest.size() != names.size()) {
    return "skeleton arrays differ in length (names " + std::to_string(names.size()) +
           ", parents " + std::to_string(parents.size()) + ", rest " + std::to_string(rest.size()) +
           ")";
  }
  std::unordered_set<std::string> seen;
  for (int i = 0; i < size(); ++i) {
    if (names[i].empty()) {
      return "joint " + std::to_string(i) + " has no name";
    }
    if (!seen.insert(names[i]).second) {
      return "joint name '" + names[i] + "' is used twice";
    }
    if (parents[i] < -1 || parents[i] >= i) {
      return "joint '" + names[i] + "' has parent " + std::to_string(parents[i]) +
             ", expected -1 or an index below " + std::to_string(i);
    }
    const float norm = glm::length(rest[i].rotation);
    if (!std::isfinite(norm) || std::abs(norm - 1.0F) > 1e-3F) {
      return "joint '" + names[i] + "' has a rest rotation that is not a unit quaternion";
    }
  }
  return std::nullopt;
}

} // namespace emotionize
