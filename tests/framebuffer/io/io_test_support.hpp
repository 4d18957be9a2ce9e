// Shared by the io suites: a scratch folder per test, test images, and the
// pixels of a view as bytes for exact comparison.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "colourconv/fb/half.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/sample_rules.hpp"

namespace colourconv::fb::test {

// Tolerances of the io suites (their reasons beside them).
//
// JPEG at quality 95 with 4:2:0 chroma on smooth 64x48 gradients: the mean
// error of a code is well under one code and no code moves by more than a
// few (libjpeg-turbo's islow DCT; measured 0.4 mean and 4 max).
inline constexpr double kJpegMeanCodes = 1.5;
inline constexpr int kJpegMaxCodes = 8;
// An ICC profile stores XYZ as s15Fixed16 (steps of 1.5e-5) adapted to D50
// by a 'chad' matrix of the same precision: the chromaticities recovered from
// it are within 1e-4 of the ones it was made from.
inline constexpr double kIccChromaticity = 1e-4;
// PNG cHRM stores chromaticities ×100000 as integers: within 0.5e-5.
inline constexpr double kPngChromaticity = 0.5e-5 + 1e-12;
// Half floats hold 11 significant bits: relative error 2^-11 after rounding.
inline constexpr double kHalfRelative = 1.0 / 2048;

// A fresh folder under the system's temporary folder, removed with all it
// holds when the test ends.
class TempDir {
 public:
  TempDir() {
    static std::atomic<unsigned> counter{0};
    std::random_device random;
    const std::string name = "colourconv-io-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++) + "-" + std::to_string(random());
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // The names of everything in the folder (temporary files included).
  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      names.insert(e.path().filename().string());
    return names;
  }

 private:
  std::filesystem::path path_;
};

// Each row's pixel bytes in display order, the bits after a sub-byte row's
// last pixel cleared: equal for equal pixels whatever the strides.
inline std::vector<std::uint8_t> pixel_bytes(const ConstImageView& v) {
  std::vector<std::uint8_t> out;
  const std::size_t row = v.layout().row_bytes();
  const std::size_t bits = v.width() * v.format().bits_per_pixel;
  for (std::size_t y = 0; y < v.height(); ++y) {
    const std::size_t start = out.size();
    for (std::size_t i = 0; i < row; ++i) out.push_back(static_cast<std::uint8_t>(v.row(y)[i]));
    if (bits % 8 != 0) out[start + row - 1] &= static_cast<std::uint8_t>(0xFF << (8 - bits % 8));
  }
  return out;
}

// An image whose bytes are a smooth pattern (gradients in x and y, so lossy
// codecs behave), plausible for every format: integer samples from the
// pattern, floats in 0–1 (alpha too), sub-byte codes cycling.
inline Image pattern_image(const PixelFormat& f, std::size_t w = 37, std::size_t h = 23,
                           std::size_t stride = 0) {
  Image image = *Image::make(w, h, f, stride);
  const ImageView v = image.view();
  for (std::size_t y = 0; y < h; ++y) {
    std::byte* row = v.row(y);
    if (f.packing == Packing::SubByte) {
      const std::size_t bits = f.bits_per_pixel;
      for (std::size_t x = 0; x < w; ++x) {
        const std::uint32_t code =
            static_cast<std::uint32_t>((x + 3 * y) % (std::size_t{1} << bits));
        const std::size_t bit = x * bits;
        const unsigned shift = static_cast<unsigned>(8 - bits - bit % 8);
        row[bit / 8] =
            static_cast<std::byte>(static_cast<unsigned>(row[bit / 8]) | (code << shift));
      }
      continue;
    }
    for (std::size_t x = 0; x < w; ++x)
      for (std::size_t c = 0; c < f.channel_count; ++c) {
        const ChannelField& field = f.fields[c];
        const double t = (static_cast<double>(x) / static_cast<double>(w) * (1 + c) +
                          static_cast<double>(y) / static_cast<double>(h) * (2 - 0.5 * c)) /
                         3.0;
        const double u = t - static_cast<int>(t);  // 0–1
        const double value = field.channel == Channel::A ? 0.25 + 0.75 * u : u;
        std::byte* p = row + x * f.bytes_per_pixel() + field.shift / 8;
        if (f.sample == SampleType::Float) {
          const float v32 = static_cast<float>(value);
          std::memcpy(p, &v32, 4);
        } else if (f.sample == SampleType::Half) {
          const std::uint16_t half = float_to_half(static_cast<float>(value));
          p[0] = static_cast<std::byte>(half), p[1] = static_cast<std::byte>(half >> 8);
        } else {
          const std::uint32_t code = float_to_code(static_cast<float>(value), field.bits);
          for (unsigned b = 0; b < field.bits / 8u; ++b)
            p[b] = static_cast<std::byte>(code >> (8 * b));
        }
      }
    if (f.alpha == AlphaKind::Premultiplied && f.fields[0].bits == 8 && !f.is_float()) {
      // Colour ≤ alpha, as pre-multiplied values must be (8-bit formats).
      const ChannelField* a = f.field(Channel::A);
      for (std::size_t x = 0; x < w; ++x) {
        std::byte* px = row + x * f.bytes_per_pixel();
        const unsigned alpha = static_cast<unsigned>(px[a->shift / 8]);
        for (std::size_t c = 0; c < f.channel_count; ++c)
          if (f.fields[c].channel != Channel::A)
            px[f.fields[c].shift / 8] = static_cast<std::byte>(
                static_cast<unsigned>(px[f.fields[c].shift / 8]) * alpha / 255);
      }
    }
  }
  return image;
}

}  // namespace colourconv::fb::test
