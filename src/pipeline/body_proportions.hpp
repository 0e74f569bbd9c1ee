#pragma once
// The procedural body's proportions for a mapped character (io/body_mesh.hpp): its height from
// the character frame, and a tip for each joint that ends the body (head, hands, toes), sized
// from the body: the head 13% of the height long (a head is about 1/7.5 of the stature) with a
// radius of 6% of it, growing on from the neck; a hand 75% of its forearm long; toes 40% of the
// foot (ankle to toes) long. The body mesh draws a tip only where no bone starts at the joint.

#include "core/clip.hpp"
#include "io/body_mesh.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

[[nodiscard]] BodyProportions bodyProportions(const Skeleton& skeleton,
                                              const HumanoidMapping& mapping);

} // namespace emotionize
