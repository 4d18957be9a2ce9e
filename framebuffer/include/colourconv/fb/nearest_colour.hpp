// NearestColour: which palette entry is closest to a colour, measured in a
// perceptual space (CIELAB ΔE*ab or OKLab ΔEOK, Euclidean in either), the
// search that maps a true-colour image onto a CLUT.
//
// Coordinates: an entry (r, g, b) is the colour r/255, g/255, b/255 encoded
// in the image's RgbSpace; it is decoded by the space's transfer function,
// taken to XYZ (relative to D65 for OKLab, as Ottosson defines it; relative
// to the space's white for CIELAB) and to the matching space, and rounded to
// float. coordinates() gives them. The squared distance is
// (e0 − q0)² + (e1 − q1)² + (e2 − q2)², in float, in that order.
//
// The result is exact — it is what the brute-force search returns:
// 1. for a query of 8-bit codes (every channel exactly c/255), an entry of
//    exactly that colour, the lowest-indexed if several;
// 2. otherwise the entry of least squared distance, ties to the lowest index
//    (if every distance is NaN, as for a NaN query, index 0).
// nearest_brute_force() is that definition, written as the loop; the tests
// compare the fast search against it on random colours. Alpha takes no
// part: entries are compared by colour.
//
// How it is fast (same answers, tests/framebuffer/nearest_colour_test.cpp):
// - 8-bit queries (nearest8, and nearest() of values that are 8-bit codes)
//   are answered from a table of all 2^24 colours, filled lazily one cell of
//   4×4×4 colours at a time: the cell's 64 colours are converted, their
//   bounding box in the matching space bounds which entries can win (an entry
//   whose least distance to the box exceeds another entry's greatest cannot),
//   and each colour is resolved over those few candidates with the exact
//   distance. Memory: 16 MiB of results, reserved but touched only where
//   cells are filled, plus 256 KiB of cell states.
// - other queries go through a k-d tree over the entries
//   (framebuffer/src/detail/kd_tree.hpp says why its pruning is exact).
//
// Thread safety: a NearestColour is immutable to its users and may be shared
// by any number of threads; the table is filled without locks (a cell is
// claimed by one thread with a compare-and-swap, published with
// release/acquire; a thread that finds a cell being filled answers that
// query without the table). Copies share the plan and the table.
//
// Example: with the palette {black, white} in sRGB, nearest8(200, 200, 200)
// is 1 and nearest8(60, 60, 60) is 0 (OKLab L 0.83 and 0.36 against 0 and 1).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "colourconv/fb/palette.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class MatchSpace : std::uint8_t { CIELAB, OKLab };

// "lab" / "cielab" or "oklab".
Result<MatchSpace> match_space_by_name(std::string_view name);

class NearestColour {
 public:
  // Entries are colours encoded in `space` (the image's RGB space).
  NearestColour(const Palette& palette, const RgbSpace& space = sRGB_space(),
                MatchSpace match = MatchSpace::OKLab);

  // Encoded RGB in 0–1 of the palette's space (values outside, NaN and ±Inf
  // are accepted and go through the formulas).
  std::uint8_t nearest(float r, float g, float b) const noexcept;
  std::uint8_t nearest8(std::uint8_t r, std::uint8_t g, std::uint8_t b) const noexcept;
  // nearest8(r, g, b) for a caller that holds the colour's coordinates
  // already (coordinates(r / 255.0f, …), or the matching space's own for
  // 8-bit codes): rule 1, then the k-d tree, without the 8-bit table.
  std::uint8_t nearest8(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                        const std::array<float, 3>& coordinates) const noexcept;

  // The definition the fast searches are tested against, as a loop over
  // every entry (rule 1, then rule 2 above). For tests and benchmarks.
  std::uint8_t nearest_brute_force(float r, float g, float b) const noexcept;

  // The colour in the matching space (for a caller that keeps its own
  // statistics in the same coordinates).
  std::array<float, 3> coordinates(float r, float g, float b) const noexcept;
  // The entries' coordinates, in palette order.
  std::span<const std::array<float, 3>> entry_coordinates() const noexcept;

  std::size_t size() const noexcept;
  MatchSpace match() const noexcept;

 private:
  struct Plan;
  std::shared_ptr<const Plan> plan_;
};

}  // namespace colourconv::fb
