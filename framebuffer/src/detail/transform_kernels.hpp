// The colour-space conversion of 8-bit RGB pixels, written once with
// Highway for every SIMD target (simd_targets.hpp): Transform's 8-bit
// RGB → RGB path (transform.hpp), correctly rounded, over any layout of
// three or four bytes a pixel (RGB888, BGR888, RGBA8888, BGRA8888, XRGB…),
// straight alpha passed through. Each lane computes exactly what
// Transform::apply computes for a pixel — the decoding table, the folded
// matrix and the error bound in float lanes with no fused multiply-add, the
// code from CodeThresholds' cells — and the pixels it marks near a threshold
// go to Transform::apply_exactly, so every target writes the same bytes
// (tested for all 2²⁴ colours on every target the machine has).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "colourconv/conversion/transform.hpp"
#include "colourconv/fb/pixel_format.hpp"
#include "detail/simd_targets.hpp"

namespace colourconv::fb::detail {

struct Transform8Params {
  std::uint8_t in_bytes = 3, out_bytes = 3;  // 3 or 4
  std::array<std::uint8_t, 3> source_rgb{};  // the source bytes of R, G, B
  // Destination byte j: 0–2 the converted R, G, B; kFromSource + i the
  // source's byte i (alpha); kOpaqueByte 0xFF.
  std::array<std::uint8_t, 4> destination{};
  static constexpr std::uint8_t kFromSource = 4, kOpaqueByte = 0xFF;
};

using Transform8Kernel = void (*)(const Transform& transform, const std::byte* src, std::byte* dst,
                                  std::size_t width, const Transform8Params& params);

struct Transform8Path {
  std::string name;  // "rgb888-rgba8888-transform/avx3"
  Transform8Kernel kernel = nullptr;
  Transform8Params params;
};

// The kernel for a pair of formats whose pixels are three or four 8-bit
// bytes with R, G and B, when `transform` has the 8-bit plan
// (Transform::eight_bit_plan) and the destination's alpha is a copy of the
// source's or opaque.
std::optional<Transform8Path> find_transform8_path(const PixelFormat& src, const PixelFormat& dst,
                                                   const Transform& transform,
                                                   const SimdTarget& target);

}  // namespace colourconv::fb::detail
