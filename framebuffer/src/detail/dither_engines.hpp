// The two dithering engines behind dither(): error diffusion and ordered
// dithering, each reading rows from a RowSource and writing choices to a
// RowSink, with the levels (or palette) planned once by dither.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "colourconv/fb/error_diffusion.hpp"
#include "colourconv/fb/nearest_colour.hpp"
#include "colourconv/fb/threshold_mask.hpp"
#include "detail/dither_levels.hpp"
#include "detail/dither_palette.hpp"
#include "detail/dither_rows.hpp"
#include "detail/simd_targets.hpp"

namespace colourconv::fb::detail {

// A palette target: the entries' colours in the working domain and the box
// they span there (per channel), the rounding of a working value to the
// nearest 8-bit code in encoded values (256 levels whose decision points are
// the half codes, taken to the domain), and the search that takes that code
// to an entry: by encoded RGB distance, or NearestColour's perceptual one.
struct PaletteLevels {
  std::optional<RgbNearest> rgb;
  std::optional<NearestColour> perceptual;
  LevelSet code8;
  std::vector<std::array<float, 3>> entries;
  std::array<float, 3> low{}, high{};
  // The range of v whose error is carried: the box, widened to −½ or 1½
  // where an entry reaches the domain's 0 or 1 (dither_diffusion.cpp).
  std::array<float, 3> carry_low{}, carry_high{};

  std::uint8_t nearest8(std::uint8_t r, std::uint8_t g, std::uint8_t b) const noexcept {
    return rgb ? rgb->nearest(r, g, b) : perceptual->nearest8(r, g, b);
  }
};

struct EnginePlan {
  int channels = 1;                      // 1 (grey) or 3 (R, G, B)
  std::array<LevelSet, 3> levels;        // per channel, for level targets
  std::optional<PaletteLevels> palette;  // for a palette target
};

// Thresholds of an ordered method for one row at a time: a mask's table
// tiled, or a screen evaluated per pixel.
class ThresholdRows {
 public:
  explicit ThresholdRows(const ThresholdMask& mask);
  explicit ThresholdRows(ClusteredDotScreen screen);
  explicit ThresholdRows(float constant);  // the same threshold everywhere
  void fill(std::size_t y, float* t, std::size_t width) const noexcept;
  // The rows after which the thresholds repeat: a mask's height, or 0 for
  // a screen, evaluated at every pixel.
  std::size_t period_rows() const noexcept { return screen_ ? 0 : height_; }
  std::size_t period_columns() const noexcept { return width_; }

 private:
  std::size_t width_ = 1, height_ = 1;
  std::vector<float> table_;  // width_ × height_
  std::optional<ClusteredDotScreen> screen_;
};

// In raster order rows run as a wavefront on `threads` workers (strips.hpp;
// the bytes are the same for every count), each with its own copy of
// `source` and `sink`; serpentine order, and a streamed source or sink, run
// on the calling thread.
Result<bool> run_error_diffusion(RowSource& source, RowSink& sink, const EnginePlan& plan,
                                 DiffusionKernelId kernel, bool serpentine, float amount,
                                 unsigned threads);

// `spread`: the reach of the threshold for a palette target (ignored for
// levels). Rows run on `threads` workers (strips.hpp), each strip with its
// own copy of `source` and `sink`. With `simd`, two levels a channel from
// RGB888 to RGB888 or GREY8 to GREY8 under a mask run the byte kernel
// (threshold_kernels.hpp) at that target, on the engine's decisions
// tabulated for every code and cell: the same bytes.
Result<bool> run_ordered(const RowSource& source, const RowSink& sink, const EnginePlan& plan,
                         const ThresholdRows& thresholds, float spread, unsigned threads,
                         const SimdTarget* simd = nullptr);

}  // namespace colourconv::fb::detail
