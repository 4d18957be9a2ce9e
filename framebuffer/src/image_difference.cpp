#include "colourconv/fb/image_difference.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "colourconv/difference/delta_e.hpp"
#include "detail/rgb888.hpp"

namespace colourconv::fb {

Result<DeltaEStatistics> delta_E_2000_statistics(ConstImageView reference, ConstImageView test) {
  if (reference.width() != test.width() || reference.height() != test.height())
    return Error{"cannot compare a " + std::to_string(reference.width()) + "x" +
                 std::to_string(reference.height()) + " image with a " +
                 std::to_string(test.width()) + "x" + std::to_string(test.height()) +
                 " one (expected the same size)"};
  const RgbSpace& space = reference.space();
  Result<detail::Rgb888> a = detail::to_rgb888(reference, space);
  if (!a) return a.error();
  Result<detail::Rgb888> b = detail::to_rgb888(test, space);
  if (!b) return b.error();
  const detail::Lab8 lab(space);
  std::vector<double> values;
  values.reserve(reference.width() * reference.height());
  double sum = 0;
  for (std::size_t y = 0; y < reference.height(); ++y) {
    const std::byte* pa = a->view.row(y);
    const std::byte* pb = b->view.row(y);
    for (std::size_t x = 0; x < reference.width(); ++x) {
      const std::uint32_t ca = detail::pack_rgb(pa + 3 * x), cb = detail::pack_rgb(pb + 3 * x);
      const double d = ca == cb ? 0.0 : delta_E_2000(lab(ca), lab(cb));
      values.push_back(d);
      sum += d;
    }
  }
  DeltaEStatistics s;
  s.pixels = values.size();
  s.mean = sum / static_cast<double>(values.size());
  const std::size_t rank = (95 * values.size() + 99) / 100;  // ⌈0.95 n⌉
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank - 1),
                   values.end());
  s.p95 = values[rank - 1];
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

}  // namespace colourconv::fb
