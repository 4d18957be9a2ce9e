#include "colourconv/fb/palette.hpp"

#include <algorithm>
#include <string>

namespace colourconv::fb {

Result<Palette> Palette::make(std::vector<Rgba8> entries) {
  if (entries.empty()) return Error{"a palette needs at least one entry"};
  if (entries.size() > kMaxEntries)
    return Error{"a palette holds at most 256 entries, " + std::to_string(entries.size()) +
                 " were given"};
  return Palette(std::move(entries));
}

bool Palette::has_alpha() const noexcept {
  return std::any_of(entries_.begin(), entries_.end(), [](const Rgba8& e) { return e.a != 255; });
}

}  // namespace colourconv::fb
