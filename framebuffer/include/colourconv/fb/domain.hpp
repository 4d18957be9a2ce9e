// The domain pixel arithmetic is done in — luma, dithering, compositing:
//   Linear   on linear light: the encoded values decoded by the image's
//            transfer function (its RGB space), the result re-encoded;
//   Encoded  on the encoded values as stored, the code values a display is
//            sent (what video luma Y', ImageMagick's dithering and browsers'
//            compositing do).
// Each operation documents its own default.
#pragma once

#include <cstdint>
#include <string_view>

#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class Domain : std::uint8_t { Linear, Encoded };

// "linear" or "encoded" (case-insensitive).
Result<Domain> domain_by_name(std::string_view name);
std::string_view domain_name(Domain domain) noexcept;

}  // namespace colourconv::fb
