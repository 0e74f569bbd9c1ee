#pragma once
// The filmstrip picture ({stem}.preview.png): what each variant did, at a glance.
//
// Top: one row per PreviewInput row (the source first), the body from the side
// (preview/side_view.hpp) at kMatchedMoments matched moments (preview/matched_moments.hpp:
// the same source phase in every row, through each row's time warp), all on one scale (pixels
// per metre from the source's height), each pose centred on its hips above the floor (the
// source's lowest foot), planted feet marked on the floor in their side's colour. Below: the
// main end effector's speed relative to the body (preview/effector_speed.hpp) over each row's
// own time, and one band per row with its periods (coloured by category, boundaries as ticks)
// and foot contacts (left above, right below). Last: a legend and the report's measured changes
// per variant. Size: filmstripLayout(rows) (preview/filmstrip_layout.hpp).

#include <vector>

#include "core/result.hpp"
#include "preview/preview_input.hpp"

namespace emotionize {

// PNG bytes. Needs at least one row; errors only when Cairo cannot encode.
[[nodiscard]] Result<std::vector<unsigned char>> drawFilmstrip(const PreviewInput& input);

} // namespace emotionize
