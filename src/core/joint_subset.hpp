#pragma once
// A part of a skeleton closed under "parent of": the joints a computation reads, plus all
// their ancestors. Forward kinematics over it performs, for each of its joints, the same
// products in the same order as localToModel over the whole skeleton, so the results are
// bit-identical; it only skips the joints nobody reads. A mocap rig spends most of its joints
// on fingers and end sites, while segmentation, measurements and constraints read the limbs'
// main chains, a quarter of them or less.

#include <span>
#include <vector>

#include "core/skeleton.hpp"

namespace emotionize {

class JointSubset {
public:
  // `joints` may repeat and may hold -1 (an unmapped role), which is ignored; every other
  // entry must be a joint of `skeleton`.
  JointSubset(const Skeleton& skeleton, std::span<const int> joints);

  // Ascending, so parents come before their children.
  [[nodiscard]] const std::vector<int>& joints() const { return joints_; }
  [[nodiscard]] int size() const { return static_cast<int>(joints_.size()); }
  [[nodiscard]] bool contains(int joint) const { return column(joint) >= 0; }
  // The joint's position in joints(), or -1 when it is not in the subset.
  [[nodiscard]] int column(int joint) const;

private:
  std::vector<int> joints_;
  std::vector<int> column_; // per joint of the skeleton
};

} // namespace emotionize
