#include "colourconv/fb/colour_cycling.hpp"

#include <algorithm>
#include <charconv>
#include <string>
#include <vector>

namespace colourconv::fb {
namespace {

// a mod m in [0, m), for any sign of a.
std::int64_t wrap(std::int64_t a, std::int64_t m) {
  const std::int64_t r = a % m;
  return r < 0 ? r + m : r;
}

Error bad_spec(std::string_view spec, std::string_view why) {
  return Error{"cycle '" + std::string(spec) + "': " + std::string(why) +
               " (expected START:END:STEPS, 0 <= START <= END <= 255, e.g. 2:5:1)"};
}

}  // namespace

Result<CycleSpec> cycle_spec_by_name(std::string_view spec) {
  std::int64_t fields[3] = {0, 0, 1};
  std::size_t count = 0;
  std::string_view rest = spec;
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view field = rest.substr(0, colon);
    if (count == 3) return bad_spec(spec, "too many fields");
    std::int64_t v = 0;
    const char* first = field.data();
    if (field.size() > 1 && field.front() == '+' && field[1] != '-') ++first;
    const auto [end, ec] = std::from_chars(first, field.data() + field.size(), v);
    if (field.empty() || ec != std::errc{} || end != field.data() + field.size()) {
      std::string why(1, '\'');
      why.append(field).append("' is not a whole number");
      return bad_spec(spec, why);
    }
    fields[count++] = v;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  if (count < 2) return bad_spec(spec, "START and END are needed");
  if (fields[0] < 0 || fields[1] < fields[0] || fields[1] > 255)
    return bad_spec(spec, "the range is not within 0-255 or START > END");
  return CycleSpec{static_cast<std::size_t>(fields[0]), static_cast<std::size_t>(fields[1]),
                   fields[2]};
}

Result<Palette> rotate_entries(const Palette& palette, std::size_t start, std::size_t end,
                               std::int64_t steps) {
  if (start > end || end >= palette.size())
    return Error{"cannot rotate entries " + std::to_string(start) + " to " + std::to_string(end) +
                 " of a palette of " + std::to_string(palette.size()) +
                 " (expected start <= end < the palette's size)"};
  const auto length = static_cast<std::int64_t>(end - start + 1);
  const std::int64_t shift = wrap(steps, length);
  std::vector<Rgba8> entries(palette.entries().begin(), palette.entries().end());
  // Moving each colour `shift` places up is std::rotate's right rotation.
  std::rotate(entries.begin() + static_cast<std::ptrdiff_t>(start),
              entries.begin() + static_cast<std::ptrdiff_t>(end + 1) - shift,
              entries.begin() + static_cast<std::ptrdiff_t>(end + 1));
  return Palette::make(std::move(entries));
}

Result<Palette> cycle_frame(const Palette& base, std::span<const CycleSpec> specs,
                            std::int64_t frame) {
  Result<Palette> p =
      Palette::make(std::vector<Rgba8>(base.entries().begin(), base.entries().end()));
  if (!p) return p.error();
  for (const CycleSpec& s : specs) {
    if (s.start > s.end || s.end >= base.size())
      return Error{"cycle " + std::to_string(s.start) + ":" + std::to_string(s.end) + ":" +
                   std::to_string(s.steps) + " reaches beyond the palette of " +
                   std::to_string(base.size()) + " entries"};
    const auto length = static_cast<std::int64_t>(s.end - s.start + 1);
    // frame · steps mod L without overflow.
    const std::int64_t shift = wrap(wrap(frame, length) * wrap(s.steps, length), length);
    p = rotate_entries(*p, s.start, s.end, shift);
    if (!p) return p.error();
  }
  return p;
}

}  // namespace colourconv::fb
