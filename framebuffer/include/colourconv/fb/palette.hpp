// Palette: a colour look-up table (CLUT) of up to 256 entries, as indexed
// frame buffers and palette files (PNG PLTE + tRNS, GIF, BMP) hold it: 8 bits
// per channel, with an alpha per entry (255 = opaque).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "colourconv/result.hpp"

namespace colourconv::fb {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend constexpr bool operator==(const Rgba8&, const Rgba8&) = default;
};

class Palette {
 public:
  static constexpr std::size_t kMaxEntries = 256;

  Palette() = default;
  // 1 to 256 entries; more is an error that says how many were given.
  static Result<Palette> make(std::vector<Rgba8> entries);

  std::size_t size() const noexcept { return entries_.size(); }
  bool empty() const noexcept { return entries_.empty(); }
  const Rgba8& operator[](std::size_t i) const noexcept { return entries_[i]; }
  Rgba8& operator[](std::size_t i) noexcept { return entries_[i]; }
  std::span<const Rgba8> entries() const noexcept { return entries_; }
  std::span<Rgba8> entries() noexcept { return entries_; }
  // Whether any entry is not opaque (a file needs tRNS).
  bool has_alpha() const noexcept;

  friend bool operator==(const Palette&, const Palette&) = default;

 private:
  explicit Palette(std::vector<Rgba8> entries) : entries_(std::move(entries)) {}
  std::vector<Rgba8> entries_;
};

}  // namespace colourconv::fb
