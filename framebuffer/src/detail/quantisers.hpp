// The palette generators behind quantise() (quantise.hpp describes them),
// over an image's distinct colours with their pixel counts, in the matching
// space's coordinates. Each returns centres (means) in those coordinates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "detail/kd_tree.hpp"

namespace colourconv::fb::detail {

struct WeightedColour {
  Point3 x{};                // matching-space coordinates
  std::uint32_t packed = 0;  // r << 16 | g << 8 | b
  double weight = 0;         // pixels
};

using Centre = std::array<double, 3>;

// k ≥ 1 boxes; fewer only if there are fewer than k colours.
std::vector<Centre> median_cut(std::span<const WeightedColour> colours, std::size_t k);

// k ≥ 1 leaves; fewer only if there are fewer than k colours.
std::vector<Centre> octree_quantise(std::span<const WeightedColour> colours, std::size_t k);

struct KMeansResult {
  std::vector<Centre> centres;  // the movable ones, refined
  int iterations = 0;
};
// `seeds` are the movable centres' starting points; `fixed` centres take part
// in the assignment but never move. The assignment runs on `threads` workers
// (0: every core); the result is the same for every count.
KMeansResult kmeans(std::span<const WeightedColour> colours, std::vector<Centre> seeds,
                    std::span<const Point3> fixed, int max_iterations, double tolerance,
                    unsigned threads = 1);

}  // namespace colourconv::fb::detail
