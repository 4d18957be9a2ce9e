// Colour cycling: animation by rotating a range of CLUT entries while the
// frame buffer's indices stay as they are (the course text's animated ocean:
// index 1 blue, runs of indices 2, 3, 4, 5 in lighter blues scattered
// through it, "the colour values in the CLUT at indices 2,3,4,5 could be
// rotated successively, so changing the displayed colours and causing the
// waves to animate/ripple (but without the CPU overhead of writing to
// multiple locations in the frame buffer)").
//
// Direction: rotating [start, end] by n moves every colour n places up the
// range, wrapping at its end: the colour at start + k goes to
// start + ((k + n) mod L), L = end − start + 1. So with n = 1 the colour of
// `end` comes round to `start`; n < 0 turns the other way; n ≡ 0 (mod L)
// leaves the palette as it was. Entries outside the range are untouched.
//
// A cycle spec "START:END:STEPS" (e.g. "2:5:1") rotates [START, END] by
// STEPS every frame; frame k of the animation is the base palette with each
// range rotated by k·STEPS, the ranges applied in the order given (frame 0
// is the base palette). Frames repeat with period L / gcd(L, |STEPS|).
//
// Example: base entries 2–5 = S1 S2 S3 S4 and spec 2:5:1 give frame 1 =
// S4 S1 S2 S3, frame 2 = S3 S4 S1 S2, frame 4 = the base again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "colourconv/fb/palette.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

struct CycleSpec {
  std::size_t start = 0, end = 0;  // entries, inclusive
  std::int64_t steps = 1;          // places a frame; negative turns the other way
  friend constexpr bool operator==(const CycleSpec&, const CycleSpec&) = default;
};

// "START:END:STEPS" (STEPS may be negative; ":STEPS" may be left out for 1);
// START ≤ END ≤ 255.
Result<CycleSpec> cycle_spec_by_name(std::string_view spec);

// The palette with [start, end] rotated by `steps`; an error if the range is
// empty (start > end) or reaches beyond the palette.
Result<Palette> rotate_entries(const Palette& palette, std::size_t start, std::size_t end,
                               std::int64_t steps);

// Frame `frame` (any integer; negative runs the cycle backwards) of the
// animation the specs describe.
Result<Palette> cycle_frame(const Palette& base, std::span<const CycleSpec> specs,
                            std::int64_t frame);

}  // namespace colourconv::fb
