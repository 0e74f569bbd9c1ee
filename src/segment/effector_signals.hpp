#pragma once
// Joint trajectories relative to the character, for finding periods.
//
// Body space: origin at the hips joint, axes of the character frame (x = right, y = up,
// z = forward, metres), turned with the character: at each frame the hips' heading (the
// rotation about `up` of the line between the thighs, or the shoulders when the legs are not
// mapped) is removed, so walking forward, turning or drifting does not swamp the limb motion.
// Model space: the clip's own space (metres, root motion included).

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/clip.hpp"
#include "core/joint_subset.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

// Model-space positions of some joints (and their ancestors) at every frame. Reading a joint
// outside `joints` is a programming error and throws std::logic_error.
struct ModelTracks {
  JointSubset joints;
  int frame_count = 0;
  std::vector<glm::vec3> positions; // positions[k * joints.size() + joints.column(j)]

  [[nodiscard]] glm::vec3 at(int frame, int joint) const;
  // The model-space trajectory of one joint.
  [[nodiscard]] std::vector<glm::vec3> track(int joint) const;
};

// Tracks of `joints` (-1 entries, unmapped roles, are ignored), with bit-identical positions
// to a whole-skeleton forward kinematics pass.
[[nodiscard]] ModelTracks computeModelTracks(const Clip& clip, std::span<const int> joints);

// The joints bodyTrack(tracks, mapping, joint) reads: `joint`, the hips and the heading pair.
[[nodiscard]] std::vector<int> bodyTrackJoints(const HumanoidMapping& mapping, int joint);

// The joints bodyCentreTrack reads.
[[nodiscard]] std::vector<int> bodyCentreJoints(const HumanoidMapping& mapping);

// The trajectory of `joint` in body space. An unmapped hips role gives model-space positions
// expressed on the character axes.
[[nodiscard]] std::vector<glm::vec3> bodyTrack(const ModelTracks& tracks,
                                               const HumanoidMapping& mapping, int joint);

// The same, computing only the tracks it needs from `clip`.
[[nodiscard]] std::vector<glm::vec3> bodyTrack(const Clip& clip, const HumanoidMapping& mapping,
                                               int joint);

// The body centre in body space: midway between the hips and the neck (or head, or chest),
// the point that "outgoing" and "incoming" motion is measured from.
[[nodiscard]] std::vector<glm::vec3> bodyCentreTrack(const ModelTracks& tracks,
                                                     const HumanoidMapping& mapping);

} // namespace emotionize
