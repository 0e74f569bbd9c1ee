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
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

// Model-space positions of every joint at every frame, as from modelPositions(clip).
struct ModelTracks {
  int joint_count = 0;
  int frame_count = 0;
  std::vector<glm::vec3> positions; // positions[k * joint_count + j]

  [[nodiscard]] glm::vec3 at(int frame, int joint) const {
    return positions[static_cast<size_t>(frame) * joint_count + joint];
  }
  // The model-space trajectory of one joint.
  [[nodiscard]] std::vector<glm::vec3> track(int joint) const;
};

[[nodiscard]] ModelTracks computeModelTracks(const Clip& clip);

// The trajectory of `joint` in body space. An unmapped hips role gives model-space positions
// expressed on the character axes.
[[nodiscard]] std::vector<glm::vec3> bodyTrack(const ModelTracks& tracks,
                                               const HumanoidMapping& mapping, int joint);

// The body centre in body space: midway between the hips and the neck (or head, or chest),
// the point that "outgoing" and "incoming" motion is measured from.
[[nodiscard]] std::vector<glm::vec3> bodyCentreTrack(const ModelTracks& tracks,
                                                     const HumanoidMapping& mapping);

} // namespace emotionize
