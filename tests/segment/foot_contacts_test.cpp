// Foot contacts of a synthetic walk whose plants are known.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "segment/foot_contacts.hpp"
#include "segment/synthetic_body.hpp"

namespace emotionize {
namespace {

using test::kPi;

// A walk at 1 m/s with a 1 s gait cycle: each foot is planted for 0.6 s, then swings 1 m
// forward in 0.4 s along an arc 10 cm high; the right foot runs half a cycle behind the left.
// The feet are separate roots animated in model space, so their paths are exact.
constexpr double kCycle = 1.0;
constexpr double kStance = 0.6;
constexpr float kAnkle = 0.08F;

// Where one foot is at time t when its first plant starts at `phase` seconds.
glm::vec3 footAt(double t, double phase, float x) {
  const double cycles = std::floor((t - phase) / kCycle);
  const double within = t - phase - cycles * kCycle; // [0, kCycle)
  const double plant_z = cycles;                     // 1 m stride per cycle
  if (within < kStance) {
    return {x, kAnkle, static_cast<float>(plant_z)};
  }
  const double s = (within - kStance) / (kCycle - kStance);
  const double z = plant_z + 0.5 * (1.0 - std::cos(kPi * s));
  return {x, kAnkle + static_cast<float>(0.1 * std::sin(kPi * s)), static_cast<float>(z)};
}

struct Walk {
  Clip clip;
  HumanoidMapping mapping;
};

Walk syntheticWalk(double fps, int frames) {
  Walk walk;
  Skeleton& s = walk.clip.skeleton;
  const int hips = s.add("Hips", -1, Transform{{0.0F, 0.95F, 0.0F}});
  const int left = s.add("Foot_L", -1, Transform{});
  const int right = s.add("Foot_R", -1, Transform{});
  walk.mapping.roles[static_cast<int>(Role::hips)] = {hips, MatchSource::user};
  walk.mapping.roles[static_cast<int>(Role::leftFoot)] = {left, MatchSource::user};
  walk.mapping.roles[static_cast<int>(Role::rightFoot)] = {right, MatchSource::user};
  walk.clip.fps = fps;
  walk.clip.resizeFrames(frames);
  for (int k = 0; k < frames; ++k) {
    const double t = k / fps;
    walk.clip.local(k, hips).translation = {0.0F, 0.95F, static_cast<float>(t)};
    walk.clip.local(k, left).translation = footAt(t, 0.0, 0.1F);
    walk.clip.local(k, right).translation = footAt(t, 0.5, -0.1F);
  }
  return walk;
}

TEST(FootContacts, SyntheticWalkPlantsWhereTheFeetStand) {
  const double fps = 30.0;
  const Walk walk = syntheticWalk(fps, 121); // 4 s
  const std::vector<FootContact> contacts =
      findFootContacts(computeModelTracks(walk.clip, footContactJoints(walk.mapping)), walk.mapping,
                       fps, contactThresholds(1.7F, fps));
  // Plants (frames at 30 fps): left [0,18], [30,48], [60,78], [90,108]; right [0,3] (the tail
  // of a plant begun before the clip), [15,33], [45,63], [75,93], [105,120].
  struct Expected {
    Side side;
    int start;
    int end;
  };
  const std::vector<Expected> expected = {
      {Side::left, 0, 18},   {Side::right, 0, 3},   {Side::right, 15, 33},
      {Side::left, 30, 48},  {Side::right, 45, 63}, {Side::left, 60, 78},
      {Side::right, 75, 93}, {Side::left, 90, 108}, {Side::right, 105, 120}};
  ASSERT_EQ(contacts.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(contacts[i].side, expected[i].side) << "contact " << i;
    EXPECT_NEAR(contacts[i].start_frame, expected[i].start, 1) << "contact " << i;
    EXPECT_NEAR(contacts[i].end_frame, expected[i].end, 1) << "contact " << i;
  }
}

TEST(FootContacts, FeetInTheAirHaveNoContact) {
  // Both feet lifted together (a jump): nothing is below the floor level the clip itself sets,
  // except the landing frames, so only the standing stretches count.
  const double fps = 30.0;
  Walk walk = syntheticWalk(fps, 61);
  for (int k = 0; k < 61; ++k) {
    const double t = k / fps;
    const float lift =
        t > 0.5 && t < 1.5 ? static_cast<float>(0.3 * std::sin(kPi * (t - 0.5))) : 0.0F;
    walk.clip.local(k, 1).translation = {0.1F, kAnkle + lift, 0.0F};
    walk.clip.local(k, 2).translation = {-0.1F, kAnkle + lift, 0.0F};
  }
  const std::vector<FootContact> contacts =
      findFootContacts(computeModelTracks(walk.clip, footContactJoints(walk.mapping)), walk.mapping,
                       fps, contactThresholds(1.7F, fps));
  ASSERT_EQ(contacts.size(), 4U);
  for (const FootContact& c : contacts) {
    EXPECT_TRUE(c.end_frame <= 17 || c.start_frame >= 43) << c.start_frame << ".." << c.end_frame;
  }
}

TEST(FootContacts, NoFramesNoContacts) {
  Walk walk = syntheticWalk(30.0, 0);
  EXPECT_TRUE(findFootContacts(computeModelTracks(walk.clip, footContactJoints(walk.mapping)),
                               walk.mapping, 30.0, contactThresholds(1.7F, 30.0))
                  .empty());
}

} // namespace
} // namespace emotionize
