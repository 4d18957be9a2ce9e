// The two edges of every dithering engine: a RowSource reads a display row
// of the source as the values the engine wants (one or three channels, in
// the working domain, clamped), and a RowSink writes the engine's choices —
// level indices per channel, or palette indices — into the output image.
// Both read and write pixels only through the pixel plan: the format's row
// codec (pixel_codec.hpp), or convert().
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "colourconv/models/transfer.hpp"

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/dither.hpp"
#include "colourconv/fb/image.hpp"
#include "detail/dither_levels.hpp"
#include "detail/pixel_codec.hpp"

namespace colourconv::fb::detail {

// The working value of an encoded value in 0–1: the encoded value clamped
// (NaN → 0), then in the linear domain decoded by `tf`, rounded to float.
// Sources and levels go through this one function, so a source value that
// equals a level gives that level's value exactly.
float to_domain(float encoded, const TransferFunction& tf, Domain domain) noexcept;

// A transfer function's encode over 0–1 from a table: 128 nodes an octave
// from 2⁻²⁴ to 1, indexed by the float's exponent and top mantissa bits and
// interpolated linearly, so the relative spacing of the nodes is even and a
// power law (sRGB, gamma, PQ and HLG near black) is followed to about 2e-6
// relative; below 2⁻²⁴ the function itself. For the luminance of colour
// re-encoded per pixel, which would otherwise cost a pow() each.
class EncodeTable {
 public:
  EncodeTable() = default;
  explicit EncodeTable(const TransferFunction& tf);
  float operator()(float linear) const noexcept;

 private:
  static constexpr int kOctaves = 24, kPerOctave = 128;
  TransferFunction tf_;
  std::vector<float> nodes_;  // kOctaves·kPerOctave + 1
};

class RowSource {
 public:
  // `channels` 1 (the image's grey: a grey source's own channel, a colour
  // source's luma by `luma` / `luma_domain`) or 3 (R, G, B; a grey source
  // repeated).
  static Result<RowSource> make(ConstImageView image, int channels, Domain domain, LumaWeights luma,
                                Domain luma_domain);

  int channels() const noexcept { return channels_; }
  bool has_alpha() const noexcept { return has_alpha_; }
  std::size_t width() const noexcept { return image_.width(); }
  std::size_t height() const noexcept { return height_; }

  // Rows given on demand instead of from the image: row y's bytes, asked
  // for in increasing y, for an image of `height` rows streamed from a file
  // (the image made with is then any view of the same format, width, space
  // and palette). A failed row stops the engine with its error.
  using RowProvider = std::function<Result<const std::byte*>(std::size_t y)>;
  void stream_rows(std::size_t height, RowProvider provider) {
    height_ = height;
    provider_ = std::move(provider);
  }
  bool streams() const noexcept { return static_cast<bool>(provider_); }

  // Display row y: `wanted` gets channels() values a pixel, `alpha` (when
  // has_alpha()) one straight alpha in 0–1 a pixel.
  Result<bool> read(std::size_t y, float* wanted, float* alpha);

  // Encoded R, G, B in 0–1 (clamped, NaN → 0) of row y, whatever channels()
  // is: for CMYK separation, which works on code values.
  Result<bool> read_encoded_rgb(std::size_t y, float* rgb);

  // For kernels that read the bytes themselves: the image's format, row y's
  // bytes, and — for a format read by table (codes of at most 8 bits) —
  // the working value read() gives code k of colour slot c, or null.
  const PixelFormat& format() const noexcept { return image_.format(); }
  Result<const std::byte*> row_bytes(std::size_t y) const { return row_at(y); }
  const std::array<float, 256>* domain_values(std::size_t c) const noexcept {
    return codec_ ? &tables_[c].domain : nullptr;
  }

 private:
  RowSource() = default;
  Result<bool> read_general(const std::byte* row);
  Result<const std::byte*> row_at(std::size_t y) const {
    if (provider_) return provider_(y);
    return image_.row(y);
  }
  float grey_of(float r, float g, float b) const noexcept;  // encoded in, domain out
  float grey_from_linear(float r, float g, float b) const noexcept;

  ConstImageView image_;
  std::size_t height_ = 0;
  RowProvider provider_;
  int channels_ = 3;
  Domain domain_ = Domain::Linear;
  Domain luma_domain_ = Domain::Linear;
  TransferFunction tf_;
  std::array<float, 3> weights_{};
  bool has_alpha_ = false;

  // Sources of codes of at most 8 bits, not pre-multiplied: the row
  // unpacked by the format's codec (pixel_codec.hpp), each colour slot's
  // codes looked up in tables.
  struct SlotTables {
    std::array<float, 256> encoded{};  // code → encoded value in 0–1
    std::array<float, 256> domain{};   // code → working value
    std::array<float, 256> linear{};   // code → linear light (luma of colour)
  };
  Result<bool> unpack_codes(std::size_t y, const std::byte* row);
  const RowCodec* codec_ = nullptr;
  bool grey_source_ = false;
  std::array<SlotTables, 3> tables_{};
  int alpha_bits_ = 1;
  std::vector<std::uint32_t> codes_;  // the row, four slots a pixel
  EncodeTable encode_;                // luminance → encoded, for the encoded domain

  // Everything else: the row converted to float RGBA by convert().
  std::optional<Image> row_;
};

class RowSink {
 public:
  // An output image whose colour fields hold the codes of `channels` level
  // sets (1: the grey field; 3: R, G, B), or an INDEXED8 image for
  // write_indices (the level sets unused).
  RowSink(ImageView out, std::array<const LevelSet*, 3> levels, int channels, bool source_alpha);

  // Level indices, channels per pixel; alpha as read (or null).
  void write_levels(std::size_t y, const std::uint16_t* k, const float* alpha);
  void write_indices(std::size_t y, const std::uint8_t* index);

  // Rows handed on as they are made instead of kept: each row is written
  // into row 0 of the image made with (one row is enough), then given to
  // `consumer` with its y.
  using RowConsumer = std::function<void(std::size_t y, const std::byte* row)>;
  void stream_rows(RowConsumer consumer) { consumer_ = std::move(consumer); }
  bool streams() const noexcept { return static_cast<bool>(consumer_); }

  // For kernels that write the bytes themselves: the output's format, the
  // bytes to fill for row y, and row_written(y) once they are.
  const PixelFormat& format() const noexcept { return out_.format(); }
  std::byte* row(std::size_t y) const noexcept { return out_.row(consumer_ ? 0 : y); }
  void row_written(std::size_t y) const {
    if (consumer_) consumer_(y, out_.row(0));
  }

 private:
  ImageView out_;
  RowConsumer consumer_;
  const RowCodec* codec_;
  int channels_ = 1;
  bool source_alpha_;
  std::array<const LevelSet*, 3> levels_{};  // the set of each colour slot
  std::array<int, 4> bits_{};                // of the output's slots
  std::vector<std::uint32_t> codes_;         // a row, four slots a pixel
};

}  // namespace colourconv::fb::detail
