// ImageView (non-owning) and Image (owning): a frame buffer of width × height
// pixels of one PixelFormat, rows `stride` bytes apart (stride ≥ the row's
// bytes; the padding after a row is never read as pixels and never written),
// origin top-left, with the RGB space its values are encoded in (sRGB unless
// told) and, for indexed formats, the palette.
//
// Pixel (x, y) of a linear buffer starts at byte x·bytes_per_pixel + y·stride
// — the course text's A = x + W·y for one byte a pixel and A = 3x + S·y for
// RGB888 are the special cases — or, for sub-byte formats, at bit
// x·bits_per_pixel of row y counted from the most significant bit of the
// row's first byte.
//
// Rows may be stored out of display order (ScanOrder): an n-way interleave
// stores every n-th row together (rows 0, n, 2n, … first, then 1, n+1, …), and
// the ZX Spectrum screen stores display row y = y7…y0 as row y7 y6 y2 y1 y0 y5
// y4 y3 of its bitmap (each third of 64 rows holds its character rows'
// first scan lines, then their second, …). row(y) always takes the display
// row; convert() to a linear view puts the rows in display order.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include "colourconv/fb/page_allocator.hpp"
#include "colourconv/fb/palette.hpp"
#include "colourconv/fb/pixel_format.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class ScanOrderKind : std::uint8_t { Linear, Interleaved, ZXSpectrum };

struct ScanOrder {
  ScanOrderKind kind = ScanOrderKind::Linear;
  std::size_t ways = 1;  // Interleaved: every `ways`-th row stored together

  static constexpr ScanOrder linear() noexcept { return {}; }
  static constexpr ScanOrder interleaved(std::size_t ways) noexcept {
    return {ScanOrderKind::Interleaved, ways};
  }
  static constexpr ScanOrder zx_spectrum() noexcept { return {ScanOrderKind::ZXSpectrum, 1}; }

  // Where display row y of an image `height` rows high is stored.
  std::size_t stored_row(std::size_t y, std::size_t height) const noexcept;
  // Whether the order can describe `height` rows: ways ≥ 1 for an
  // interleave; a multiple of 64 rows for the ZX Spectrum (192 on the machine).
  Result<ScanOrder> check(std::size_t height) const;

  friend constexpr bool operator==(const ScanOrder&, const ScanOrder&) = default;
};

// "linear", "interleave:N" or "zx-spectrum".
Result<ScanOrder> scan_order_by_name(std::string_view name);

struct ImageLayout {
  std::size_t width = 0, height = 0;
  std::size_t stride = 0;  // bytes from one stored row to the next
  PixelFormat format;
  ScanOrder order;

  std::size_t row_bytes() const noexcept { return fb::row_bytes(format, width); }
  // Bytes from the first pixel to the end of the last row's pixels.
  std::size_t size_bytes() const noexcept { return stride * (height - 1) + row_bytes(); }
};

// Checks a layout: width and height ≥ 1, the row and the whole buffer
// representable, stride ≥ the row (0 = tightly packed, replaced by the row's
// bytes), the scan order valid for the height.
Result<ImageLayout> make_layout(std::size_t width, std::size_t height, const PixelFormat& format,
                                std::size_t stride = 0, ScanOrder order = {});

template <typename Byte>
class BasicImageView {
 public:
  BasicImageView() = default;
  // Fails if `bytes` is shorter than the layout's size.
  static Result<BasicImageView> make(std::span<Byte> bytes, const ImageLayout& layout,
                                     const RgbSpace& space = sRGB_space(),
                                     const Palette* palette = nullptr);

  // A read-only view of a writable one.
  operator BasicImageView<const std::byte>() const noexcept  // NOLINT(google-explicit-constructor)
      requires(!std::is_const_v<Byte>) {
    BasicImageView<const std::byte> v;
    v.data_ = data_, v.layout_ = layout_, v.space_ = space_, v.palette_ = palette_;
    return v;
  }

  std::size_t width() const noexcept { return layout_.width; }
  std::size_t height() const noexcept { return layout_.height; }
  std::size_t stride() const noexcept { return layout_.stride; }
  const PixelFormat& format() const noexcept { return layout_.format; }
  const ImageLayout& layout() const noexcept { return layout_; }
  const RgbSpace& space() const noexcept { return space_ ? *space_ : sRGB_space(); }
  const Palette* palette() const noexcept { return palette_; }
  Byte* data() const noexcept { return data_; }

  // The first byte of display row y.
  Byte* row(std::size_t y) const noexcept {
    return data_ + layout_.order.stored_row(y, layout_.height) * layout_.stride;
  }

  // The w × h pixels from (x, y), sharing this view's storage. Linear order
  // only; for sub-byte formats x must fall on a byte boundary.
  Result<BasicImageView> crop(std::size_t x, std::size_t y, std::size_t w, std::size_t h) const;

  BasicImageView with_space(const RgbSpace& space) const {
    BasicImageView v = *this;
    v.space_ = std::make_shared<const RgbSpace>(space);
    return v;
  }
  BasicImageView with_palette(const Palette* palette) const {
    BasicImageView v = *this;
    v.palette_ = palette;
    return v;
  }

 private:
  template <typename>
  friend class BasicImageView;
  friend class Image;

  Byte* data_ = nullptr;
  ImageLayout layout_;
  std::shared_ptr<const RgbSpace> space_;  // null: sRGB
  const Palette* palette_ = nullptr;
};

using ImageView = BasicImageView<std::byte>;
using ConstImageView = BasicImageView<const std::byte>;

// Owning storage: zero-filled, padding included.
class Image {
 public:
  static Result<Image> make(std::size_t width, std::size_t height, const PixelFormat& format,
                            std::size_t stride = 0, ScanOrder order = {});
  static Result<Image> make(const ImageLayout& layout);
  // For a decoder that writes every pixel: the pixel bytes are left as
  // allocated (only the padding after each row is cleared), so the memory
  // is taken page by page as rows are written rather than all at once.
  static Result<Image> make_for_overwrite(const ImageLayout& layout);

  ImageView view() noexcept;
  ConstImageView view() const noexcept;

  const ImageLayout& layout() const noexcept { return layout_; }
  std::size_t width() const noexcept { return layout_.width; }
  std::size_t height() const noexcept { return layout_.height; }
  const PixelFormat& format() const noexcept { return layout_.format; }
  std::span<std::byte> bytes() noexcept { return storage_; }
  std::span<const std::byte> bytes() const noexcept { return storage_; }

  const RgbSpace& space() const noexcept { return space_ ? *space_ : sRGB_space(); }
  void set_space(const RgbSpace& space) { space_ = std::make_shared<const RgbSpace>(space); }
  const Palette* palette() const noexcept { return palette_ ? &*palette_ : nullptr; }
  void set_palette(Palette palette) { palette_ = std::move(palette); }

 private:
  static Result<Image> allocate(const ImageLayout& layout, bool clear);

  ImageLayout layout_;
  std::vector<std::byte, PageAllocator<std::byte>> storage_;
  std::shared_ptr<const RgbSpace> space_;  // null: sRGB
  std::optional<Palette> palette_;
};

// Whether the bytes of two views (first pixel to the end of the last row's
// pixels) share any memory.
bool overlap_in_memory(const ConstImageView& a, const ConstImageView& b) noexcept;

// Buffers above this many bytes are refused rather than attempted (64 GiB).
inline constexpr std::size_t kMaxImageBytes = std::size_t{1} << 36;

}  // namespace colourconv::fb
