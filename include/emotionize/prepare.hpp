#pragma once
// emotionize public API: a Motion made ready for emotions. prepare() maps every animation's
// joints onto the humanoid reference skeleton (VRM roles: hips, spine, chest, neck, head,
// shoulders, arms, hands, legs, feet, toes; by names, then hierarchy and rest-pose geometry,
// or as the Character says), derives the character frame, segments each animation into periods
// between direction changes of its main end effector, finds foot contacts and measures the
// animation, once, however many emotions are applied to it afterwards (apply.hpp).
//
// Errors: a rig that is not a humanoid (naming the roles it lacks and how to supply a
// mapping), a character file naming joints the motion lacks, a clip that breaks clip.hpp's
// rules. Warnings about the mapping (a role guessed from the structure) are in warnings().
//
// A PreparedMotion is immutable and cheap to copy; safe to share between threads (several
// emotions may be applied to one PreparedMotion at once).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <emotionize/character.hpp>
#include <emotionize/motion.hpp>
#include <emotionize/result.hpp>

namespace emotionize::api {

class PreparedMotion {
public:
  [[nodiscard]] const Motion& motion() const;
  [[nodiscard]] std::size_t animationCount() const;
  // The number of periods animation `index` was segmented into.
  [[nodiscard]] std::size_t periodCount(std::size_t index) const;
  // "walk: rightUpperArm: found by structure", one per mapping warning, per animation.
  [[nodiscard]] const std::vector<std::string>& warnings() const;

  struct Impl; // opaque: defined inside the library

private:
  PreparedMotion() = default; // made by the library only
  std::shared_ptr<const Impl> impl_;
  friend struct detail::Access;
};

[[nodiscard]] Result<PreparedMotion> prepare(const Motion& motion, const Character& character = {});

} // namespace emotionize::api
