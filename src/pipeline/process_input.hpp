#pragma once
// One input end to end: read -> map joints -> segment periods -> for each emotion: modifier
// chain -> constraints -> encode -> write; then the report. Every clip (animation) of the
// input is processed and written into each variant (or, with --combine, into one file after
// the originals), named by pipeline/animation_names.hpp. An input without a declared up axis is
// first turned upright (pipeline/upright.hpp). Any error in reading,
// mapping or the chain fails the input (nothing of it is written); an error while writing
// fails its outputs. Each file is written atomically (io/atomic_file.hpp) under a WriteTicket
// (pipeline/interrupt.hpp); in a dry run everything is computed and encoded, nothing written.

#include <filesystem>

#include "pipeline/batch.hpp"
#include "pipeline/convert_plan.hpp"
#include "pipeline/output_names.hpp"

namespace emotionize {

[[nodiscard]] FileOutcome processInput(const std::filesystem::path& input,
                                       const OutputPaths& outputs, const ConvertPlan& plan);

} // namespace emotionize
