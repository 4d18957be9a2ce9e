// NearestColour: which palette entry is closest to a colour, measured in a
// perceptual space (CIELAB ΔE*ab or OKLab ΔEOK, Euclidean in either), the
// search that maps a true-colour image onto a CLUT.
//
// The result is exact: it is the entry a brute-force search over the palette
// returns (ties to the lowest index), and an entry equal to the colour is
// always chosen when one exists. Alpha does not take part: entries are
// compared by colour.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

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

  // Encoded RGB in 0–1 of the palette's space.
  std::uint8_t nearest(float r, float g, float b) const noexcept;
  std::uint8_t nearest8(std::uint8_t r, std::uint8_t g, std::uint8_t b) const noexcept;

  // The colour in the matching space (for a caller that keeps its own
  // statistics in the same coordinates).
  std::array<float, 3> coordinates(float r, float g, float b) const noexcept;

 private:
  std::vector<std::array<float, 3>> entries_;  // in the matching space
  std::vector<std::array<std::uint8_t, 3>> rgb8_;
  RgbSpace space_;
  MatchSpace match_;
  float linear_to_xyz_[9] = {};
};

}  // namespace colourconv::fb
