#pragma once
// Maps a clip's joints onto humanoid roles: the entry point of the mapping module.
//
// Order of trust, per role: the user's overrides, then names (mapping/name_mapper.hpp), then
// structure (mapping/structural_mapper.hpp). A limb (shoulder/upperArm/lowerArm/hand,
// upperLeg/lowerLeg/foot/toes) is taken whole from names when names give its upper, lower and
// end joint, else whole from structure, so a chain is never stitched from two guesses. The torso
// follows from the hierarchy (mapping/torso.hpp). No joint plays two roles.
//
// Checks:
// - overrides: every joint name must exist in the clip and no joint may take two roles, else an
//   error naming the role key (and MappingOverrides::origin, e.g. the --map file);
// - every required role (roleInfo(role).required) must be found, else an error listing the
//   missing roles and how to supply a mapping;
// - the mapped first frame or rest pose must be a standing humanoid
//   (mapping/character_frame.hpp), else an error saying why; skipped when the user named every
//   required role;
// - warnings (HumanoidMapping::warnings): a named left limb lying on the character's right
//   (or the reverse), names and structure choosing different limb joints, a forward direction
//   that had to be guessed.
// The character frame comes from the rest pose when that is an upright standing pose (up within
// 30 degrees of +Y), else from the first frame if it is a standing pose, else from the rest
// pose if that one is.

#include <map>
#include <string>

#include "core/clip.hpp"
#include "core/result.hpp"
#include "mapping/humanoid_mapping.hpp"

namespace emotionize {

struct MappingOverrides {
  std::map<Role, std::string> joints; // role -> joint name, from --map or the character file
  std::string origin;                 // where they came from ("rig.map.json"), for error locations
  std::string pointer; // JSON path of the mapping object in that file ("/mapping"), or ""
};

[[nodiscard]] Result<HumanoidMapping> mapHumanoid(const Clip& clip,
                                                  const MappingOverrides& overrides);

} // namespace emotionize
