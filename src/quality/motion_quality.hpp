#pragma once
// Motion quality of one emotional variant against its source: the artefacts an animator rejects
// on sight (lurches, leg spins, bent-back knees, feet through the floor or sliding, jolts of the
// time warp, broken loops), measured from the two clips and the warp alone, never from profile
// parameters. Plain numbers; pipeline/quality_json.hpp turns them into the report's "quality"
// section and quality/limits.hpp says which numbers are breaches.
//
// Inputs: `source` and `output` share one skeleton (the output of the modifier chain and the
// constraint pass); `warp` maps each output frame to the source frame it shows (output frame
// count; an empty warp is read as the identity when both clips have the same frame count);
// `mapping` and `sourceSegmentation` (its foot contacts, in source frames) are the source's.
//
// Spaces and units:
// - Angular speeds are of each mapped joint's LOCAL rotation (relative to its parent), in
//   degrees per second; accelerations in degrees per second squared (the change of the
//   angular velocity vector in the parent's frame).
// - Positions are model space (the file's space, metres); "horizontal" and "height" are
//   perpendicular to and along the vertical axis (verticalAxis of the character's up).
// - Times are the output clip's own (output.timeOf(frame), seconds, start_time_s included).
// - Rates of change are taken over an analysis step of 1/30 s (the clip's own frames: one
//   frame at 30 fps and below, round(fps / 30) frames above), so source and output at any frame
//   rate are compared on one footing and capture jitter above 15 Hz is not counted as motion.
//   No further smoothing: a lurch lasting one frame is a real peak and stays one.
//
// What each number means:
// - PeakComparison (joints' angular speed and acceleration, the hips' horizontal speed): the
//   peak and the mean over the clip, for source and output. The output's own overall speed-up
//   is mean_output / mean_source (tempo, range and stride scale peak and mean alike); the
//   relative peak is peak_output / max(peak_source * speed-up, floor): 1 when the output is the
//   source played faster or wider, above 1 when one instant outruns the rest (a lurch, a spin).
//   The floor (quality/limits.hpp) keeps joints that hardly move in the source from dividing by
//   almost nothing.
// - HingeExtension (knees and elbows): the signed flexion, degrees, 0 = straight, positive =
//   bent the way the source bends that hinge, negative = bent backwards; `beyond_deg` is how
//   far the output's straightest frame goes past min(0, the source's straightest), >= 0.
// - KneeSwivel: the direction the knee points, perpendicular to the hip-ankle line, taken from
//   the lower leg's orientation (the knee's hinge axis in the shin's frame, as the source bends
//   it), so it stays defined when the leg is straight; its largest turn over one analysis step,
//   in degrees per 1/30 s.
// - FloorPenetration: per foot and toe joint, how far the output goes below the lowest height
//   that joint has in the source; the largest, metres.
// - FootSlide: per source foot contact, the horizontal drift (modify/foot_drift.hpp) of the
//   foot over the output frames that show it, against the drift of the time-warped source over
//   the same frames; the contact with the largest excess.
// - WarpRate: the warp's rate (source seconds per output second, 1 = unchanged tempo) between
//   consecutive output frames, and its largest change from one output frame to the next.
// - LoopSeam: quality/loop.hpp.

#include <optional>
#include <vector>

#include "core/clip.hpp"
#include "mapping/humanoid_mapping.hpp"
#include "modify/time_warp.hpp"
#include "quality/loop.hpp"
#include "segment/segmentation.hpp"

namespace emotionize {

struct PeakComparison {
  double source_peak = 0.0;
  double source_mean = 0.0;
  double output_peak = 0.0;
  double output_mean = 0.0;
  double output_peak_time_s = 0.0;
  double relative_peak = 0.0; // output_peak / max(source_peak * speed_up, floor)
};

struct JointMotion {
  Role role = Role::hips;
  PeakComparison speed;        // degrees per second
  PeakComparison acceleration; // degrees per second squared
};

struct HingeExtension {
  Role role = Role::leftLowerLeg; // the hinge joint: a lower leg or lower arm
  double source_min_deg = 0.0;    // the source's straightest (most negative) flexion
  double source_max_deg = 0.0;
  double output_min_deg = 0.0;
  double output_max_deg = 0.0;
  double output_min_time_s = 0.0;
  double beyond_deg = 0.0; // max(0, min(0, source_min_deg) - output_min_deg)
};

struct KneeSwivel {
  Side side = Side::left;
  double source_max_turn_deg = 0.0; // per 1/30 s
  double output_max_turn_deg = 0.0; // per 1/30 s
  double output_time_s = 0.0;
};

struct FloorPenetration {
  double depth_m = 0.0; // >= 0
  Role role = Role::leftFoot;
  double time_s = 0.0;
};

struct FootSlide {
  int contacts = 0; // contacts measured (shown by at least one output frame)
  // The contact whose output slides most beyond the time-warped source's (when contacts > 0).
  Side side = Side::left;
  int source_start_frame = 0;
  double output_start_s = 0.0;
  double source_m = 0.0;
  double output_m = 0.0;
  double excess_m = 0.0; // output_m - source_m, may be negative
};

struct WarpRate {
  double min_rate = 1.0;
  double max_rate = 1.0;
  double max_jump = 0.0; // largest |rate change| between consecutive output frames
  double max_jump_time_s = 0.0;
};

struct MotionQuality {
  std::vector<JointMotion> joints;                     // every mapped role, in Role order
  std::optional<PeakComparison> hips_horizontal_speed; // m/s; when the hips are mapped
  std::vector<HingeExtension> hinges;                  // mapped knees and elbows
  std::vector<KneeSwivel> knees;                       // mapped leg chains
  FloorPenetration penetration;
  FootSlide slide;
  WarpRate warp;
  LoopSeam source_seam;
  LoopSeam output_seam;
};

// `output` and `source` have the same skeleton; both are valid clips.
[[nodiscard]] MotionQuality measureMotionQuality(const Clip& source, const Clip& output,
                                                 const TimeWarp& warp,
                                                 const HumanoidMapping& mapping,
                                                 const Segmentation& sourceSegmentation);

} // namespace emotionize
