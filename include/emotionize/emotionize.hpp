#pragma once
// emotionize public API, everything: turns neutral character animation into emotional
// variants in-process. Read docs/library.md for a walk-through; each header documents its
// part:
//   result.hpp     Result<T>, Status, Error (errors are values; no exception leaves the library)
//   version.hpp    the semantic version
//   clip.hpp       an animation as plain data (local transforms, metres, +Y up)
//   character.hpp  joint mapping and per-animation settings
//   motion.hpp     loading BVH, glTF, GLB, FBX, Collada from files, BVH/glTF from memory
//   profile.hpp    emotion profiles: files, JSON text, the shipped ones
//   prepare.hpp    mapping and segmentation
//   apply.hpp      one emotion on a prepared motion (modifiers, constraints, quality)
//   write.hpp      glTF/GLB/BVH bytes or files, the report
//   batch.hpp      the command line's batch conversion of files
//   preview.hpp    a conversion's preview picture and player page drawn again from its report
//
// No global state: every call works on the values it is given. Distinct objects may be used
// from different threads at once; the objects themselves are immutable.

#include <emotionize/apply.hpp>
#include <emotionize/batch.hpp>
#include <emotionize/character.hpp>
#include <emotionize/clip.hpp>
#include <emotionize/motion.hpp>
#include <emotionize/prepare.hpp>
#include <emotionize/preview.hpp>
#include <emotionize/profile.hpp>
#include <emotionize/result.hpp>
#include <emotionize/version.hpp>
#include <emotionize/write.hpp>
