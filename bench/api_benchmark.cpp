// Issue 19: the library's in-memory path, one emotion on a 2 s humanoid clip at 30 fps (61
// frames x 57 joints: the first 2 s of the shared three.js pirouette, every 4th of its 120 fps
// frames), mapping and segmentation included, no file I/O. Reported as clips per second
// (items_per_second); target: at most 1 ms per clip on one core. Beside it, the command line's
// time for the same clip as one file (read, the same work, write .glb and report), measured in
// the same run.
//
//   build/bench/api_benchmark [--benchmark_min_time=2]      (bench/README.md)

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <emotionize/emotionize.hpp>

namespace {

namespace api = emotionize::api;
namespace fs = std::filesystem;

const fs::path kPirouette =
    fs::path(EMOTIONIZE_SOURCE_DIR) / "../shared/data/bvh/three-js/pirouette.bvh";

// The 2 s, 30 fps clip, or nothing without the shared data.
const api::Motion* benchmarkClip() {
  static const std::optional<api::Motion> motion = []() -> std::optional<api::Motion> {
    emotionize::Result<api::Motion> source = api::loadMotionFile(kPirouette);
    if (!source) {
      return std::nullopt;
    }
    api::ClipData full = source->clip(0);
    api::ClipData clip = full;
    clip.fps = 30.0;
    clip.frames.clear();
    const std::size_t step = 4; // 120 fps -> 30 fps
    for (std::size_t k = 0; k <= 60 * step && k < full.frameCount(); k += step) {
      for (std::size_t j = 0; j < full.joints.size(); ++j) {
        clip.frames.push_back(full.local(k, j));
      }
    }
    emotionize::Result<api::Motion> cut = api::Motion::fromClips({clip}, "pirouette.bvh");
    if (!cut) {
      return std::nullopt;
    }
    return std::move(cut.value());
  }();
  return motion ? &*motion : nullptr;
}

bool skipWithoutData(benchmark::State& state) {
  if (benchmarkClip() == nullptr) {
    state.SkipWithError(("shared data not found: " + kPirouette.string()).c_str());
    return true;
  }
  return false;
}

void inMemory(benchmark::State& state, bool encodeToo) {
  if (skipWithoutData(state)) {
    return;
  }
  const api::Profile sad = api::shippedProfile("sad").value();
  for (auto _ : state) {
    emotionize::Result<api::PreparedMotion> prepared = api::prepare(*benchmarkClip());
    emotionize::Result<api::Variant> variant = api::applyEmotion(prepared.value(), sad);
    if (encodeToo) {
      benchmark::DoNotOptimize(api::encode(variant.value()).value().size());
    }
    benchmark::DoNotOptimize(variant.value().animationCount());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["frames"] = static_cast<double>(benchmarkClip()->clip(0).frameCount());
  state.counters["joints"] = static_cast<double>(benchmarkClip()->clip(0).joints.size());
}

void BM_MapSegmentSad(benchmark::State& state) {
  inMemory(state, false);
}
void BM_MapSegmentSadEncodeGlb(benchmark::State& state) {
  inMemory(state, true);
}

// `emotionize pirouette_2s.bvh --emotion sad`: the same clip written as BVH once, then the
// executable per iteration (process start, read, the work, .glb and report written).
void BM_CliOneFile(benchmark::State& state) {
  if (skipWithoutData(state)) {
    return;
  }
  const fs::path folder = fs::temp_directory_path() / "emotionize-api-benchmark";
  fs::create_directories(folder);
  const fs::path input = folder / "pirouette_2s.bvh";
  const api::Variant neutral = api::applyEmotion(api::prepare(*benchmarkClip()).value(),
                                                 api::shippedProfile("neutral").value())
                                   .value();
  api::EncodeOptions bvh;
  bvh.format = api::OutputFormat::bvh;
  if (!api::writeFileAtomically(input, api::encode(neutral, bvh).value())) {
    state.SkipWithError("cannot write the input");
    return;
  }
  const std::string command = std::string("'") + EMOTIONIZE_BINARY + "' '" + input.string() +
                              "' --emotion sad -q -j 1 -o '" + (folder / "out").string() + "'";
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError(("failed: " + command).c_str());
      break;
    }
  }
  state.SetItemsProcessed(state.iterations());
  fs::remove_all(folder);
}

BENCHMARK(BM_MapSegmentSad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapSegmentSadEncodeGlb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CliOneFile)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
