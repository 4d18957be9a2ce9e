// Median cut (Heckbert 1982), in the matching space: quantise.hpp.
#include <algorithm>

#include "detail/quantisers.hpp"
#include "detail/weighted_select.hpp"

namespace colourconv::fb::detail {
namespace {

struct Box {
  std::size_t begin = 0, end = 0;  // into the working order
  double weight = 0;
  double sum[3] = {0, 0, 0}, sum_squares[3] = {0, 0, 0};

  double variance(int k) const noexcept {  // weighted, times the weight
    return sum_squares[k] - sum[k] * sum[k] / weight;
  }
  double error() const noexcept { return variance(0) + variance(1) + variance(2); }
};

Box make_box(const std::vector<WeightedColour>& c, std::size_t begin, std::size_t end) {
  Box b;
  b.begin = begin, b.end = end;
  for (std::size_t i = begin; i < end; ++i) {
    b.weight += c[i].weight;
    for (int k = 0; k < 3; ++k) {
      const double x = c[i].x[k];
      b.sum[k] += c[i].weight * x;
      b.sum_squares[k] += c[i].weight * x * x;
    }
  }
  return b;
}

}  // namespace

std::vector<Centre> median_cut(std::span<const WeightedColour> colours, std::size_t k) {
  std::vector<WeightedColour> c(colours.begin(), colours.end());
  std::vector<Box> boxes;
  if (c.empty()) return {};
  boxes.push_back(make_box(c, 0, c.size()));
  while (boxes.size() < k) {
    // The splittable box of largest squared error (the first of equals).
    std::size_t chosen = boxes.size();
    double worst = -1;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      if (boxes[i].end - boxes[i].begin >= 2 && boxes[i].error() > worst)
        worst = boxes[i].error(), chosen = i;
    if (chosen == boxes.size()) break;  // every box holds one colour
    const Box box = boxes[chosen];
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (box.variance(a) > box.variance(axis)) axis = a;
    const auto first = c.begin() + static_cast<std::ptrdiff_t>(box.begin);
    const auto last = c.begin() + static_cast<std::ptrdiff_t>(box.end);
    // The weighted median along the axis (colours in order of that
    // coordinate, then of code): the first colour at which half the weight
    // is reached ends the lower box.
    const auto median = weighted_select(
        first, last, 0.5 * box.weight,
        [axis](const WeightedColour& a, const WeightedColour& b) {
          return a.x[axis] < b.x[axis] || (a.x[axis] == b.x[axis] && a.packed < b.packed);
        },
        [](const WeightedColour& a) { return a.weight; });
    std::size_t cut = box.begin + static_cast<std::size_t>(median - first) + 1;
    cut = std::clamp(cut, box.begin + 1, box.end - 1);
    boxes[chosen] = make_box(c, box.begin, cut);
    boxes.push_back(make_box(c, cut, box.end));
  }
  std::vector<Centre> centres;
  for (const Box& b : boxes)
    centres.push_back({b.sum[0] / b.weight, b.sum[1] / b.weight, b.sum[2] / b.weight});
  return centres;
}

}  // namespace colourconv::fb::detail
