#pragma once
// Periods and foot contacts of one clip: what the segmenter finds and the modifiers use.
//
// Frames are indices into the source clip. Periods cover the clip in order without overlap:
// periods[0].start_frame == 0, periods[i].end_frame == periods[i + 1].start_frame, and the
// last period ends at frameCount - 1 (boundaries are shared instants, so the time intervals
// [start, end] tile the clip). A clip with one frame has one period [0, 0].

#include <vector>

#include "core/result.hpp"
#include "mapping/humanoid_role.hpp"

namespace emotionize {

enum class PeriodCategory { outgoing, incoming, hold };

struct Period {
  int start_frame = 0;
  int end_frame = 0;
  PeriodCategory category = PeriodCategory::hold;
  float peak_speed_mps = 0.0F; // of the main end effector, relative to the body
  float path_length_m = 0.0F;  // of the main end effector, relative to the body
};

// A planted foot: frames start_frame..end_frame inclusive.
struct FootContact {
  Side side = Side::left;
  int start_frame = 0;
  int end_frame = 0;
};

// Locomotion or gesture, and the numbers that decided it (segment/action_class.hpp).
enum class ActionClass { locomotion, gesture };

struct ActionClassification {
  ActionClass action = ActionClass::gesture;
  float travel_m = 0.0F;        // the hips' largest horizontal distance from their start
  int contact_alternations = 0; // side changes between consecutive foot contacts
};

struct Segmentation {
  Role main_effector = Role::rightHand;
  int main_effector_joint = -1; // the skeleton joint playing main_effector, -1 when unmapped
  std::vector<Period> periods;
  std::vector<FootContact> contacts;
  // Whether the clip loops (first and last pose equal, root travel aside; segment/loop.hpp, the
  // one loop detector). The modifiers and constraints then treat the clip as periodic (range
  // wraps its pivots and factors round the seam and scales the loop closed, the warp's rate is
  // equal at both ends, the foot lock holds both ends alike).
  bool loops = false;
  ActionClassification action;
};

// Whether the periods tile a clip of `frameCount` frames as described above; the error names
// the first period that does not (where = "segmentation: periods[i]").
[[nodiscard]] Status checkTiling(const Segmentation& segmentation, int frameCount);
// The weaker form a time-warped segmentation keeps (modify/speed.hpp warpSegmentation): every
// period lies within the clip's frames, in order, each starting where the previous ended; a
// period may be a single instant. For debug assertions.
[[nodiscard]] bool periodsWithin(const Segmentation& segmentation, int frameCount);

} // namespace emotionize
