// How far one image is from another, pixel by pixel, in CIEDE2000: the
// figure a quantiser's result is judged by.
//
// Both images are taken to RGB888 in the reference's RGB space with
// convert() (so any pixel formats, palettes and spaces may be compared),
// decoded, taken to XYZ relative to the reference space's white (its
// normalised primary matrix) and to CIELAB relative to that white (CIE 15),
// and compared with delta_E_2000 (kL = kC = kH = 1). Alpha takes no part.
//
// Statistics over the pixels: the mean, the 95th percentile by the
// nearest-rank rule (the ⌈0.95·n⌉-th smallest of the n values) and the
// maximum, on ΔE00's L* 0–100 scale.
//
// Example: a 2×1 image (0, 0, 0), (255, 255, 255) against one of (0, 0, 0),
// (0, 0, 0): ΔE00 0 and 100, mean 50, p95 100, max 100.
#pragma once

#include <cstddef>

#include "colourconv/fb/image.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

struct DeltaEStatistics {
  double mean = 0;
  double p95 = 0;
  double max = 0;
  std::size_t pixels = 0;
};

// The images must have the same width and height.
Result<DeltaEStatistics> delta_E_2000_statistics(ConstImageView reference, ConstImageView test);

}  // namespace colourconv::fb
