// Applies one emotion to a clip held in memory and writes the variant as .glb, with
// libemotionize (find_package(emotionize) -> emotionize::emotionize; see docs/library.md).
//   apply-emotion INPUT.bvh|.gltf|.glb EMOTION OUTPUT.glb [INTENSITY]
// The output equals `emotionize INPUT --emotion EMOTION --format glb`'s byte for byte.

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include <emotionize/emotionize.hpp>

namespace api = emotionize::api;

int fail(const emotionize::Error& error) {
  std::cerr << error.message() << "\n";
  return 2;
}

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::cerr << "usage: apply-emotion INPUT EMOTION OUTPUT.glb [INTENSITY]\n";
    return 1;
  }
  const std::string input = argv[1];
  std::ifstream file(input, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(file), {}};
  if (!file) {
    return fail({input, "cannot read the file"});
  }
  // The clip is in memory now, as an engine holds it: BVH text or glTF/GLB bytes.
  const bool bvh = input.ends_with(".bvh");
  const auto motion =
      bvh ? api::loadBvhText(bytes, input)
          : api::loadGltfBytes({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()},
                               input);
  if (!motion) {
    return fail(motion.error());
  }
  const auto profile = api::shippedProfile(argv[2]); // or api::loadProfileFile("proud.json")
  if (!profile) {
    return fail(profile.error());
  }
  const auto prepared = api::prepare(*motion); // map the joints, segment into periods
  if (!prepared) {
    return fail(prepared.error());
  }
  api::ApplyOptions options;
  options.intensity = argc == 5 ? std::atof(argv[4]) : 1.0;
  const auto variant = api::applyEmotion(*prepared, *profile, options);
  if (!variant) {
    return fail(variant.error());
  }
  for (const std::string& warning : variant->warnings()) {
    std::cerr << "warning: " << warning << "\n";
  }
  const auto glb = api::encode(*variant, {.format = api::OutputFormat::glb});
  if (!glb) {
    return fail(glb.error());
  }
  if (const emotionize::Status written = api::writeFileAtomically(argv[3], *glb); !written) {
    return fail(written.error());
  }
  std::cout << argv[3] << ": " << variant->animationName(0) << ", " << variant->durationRatio(0)
            << " times the input's duration\n";
  return 0;
}
