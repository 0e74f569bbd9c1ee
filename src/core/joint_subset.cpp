#include "core/joint_subset.hpp"

#include <cassert>

namespace emotionize {

JointSubset::JointSubset(const Skeleton& skeleton, std::span<const int> joints)
    : column_(static_cast<size_t>(skeleton.size()), -1) {
  std::vector<bool> wanted(static_cast<size_t>(skeleton.size()), false);
  for (const int joint : joints) {
    assert(joint < skeleton.size()); // a negative one (an unmapped role) stands for none
    for (int j = joint; j >= 0 && !wanted[j]; j = skeleton.parents[j]) {
      wanted[j] = true;
    }
  }
  for (int j = 0; j < skeleton.size(); ++j) {
    if (wanted[j]) {
      column_[j] = static_cast<int>(joints_.size());
      joints_.push_back(j);
    }
  }
}

int JointSubset::column(int joint) const {
  return joint >= 0 && joint < static_cast<int>(column_.size()) ? column_[joint] : -1;
}

} // namespace emotionize
