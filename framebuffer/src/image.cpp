#include "colourconv/fb/image.hpp"
#include "colourconv/name_table.hpp"

#include <charconv>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <string>

namespace colourconv::fb {

namespace {

constexpr std::size_t kSizeMax = std::numeric_limits<std::size_t>::max();

std::string describe(std::size_t width, std::size_t height, const PixelFormat& format) {
  return std::to_string(width) + "x" + std::to_string(height) + " " + std::string(format.name);
}

}  // namespace

std::size_t ScanOrder::stored_row(std::size_t y, std::size_t height) const noexcept {
  switch (kind) {
    case ScanOrderKind::Linear:
      return y;
    case ScanOrderKind::Interleaved: {
      // Group g = y mod n holds rows g, g+n, …; groups before it hold
      // ceil((height − g')/n) rows each.
      const std::size_t n = ways, g = y % n, full = height / n, extra = height % n;
      const std::size_t before = g * full + (g < extra ? g : extra);
      return before + y / n;
    }
    case ScanOrderKind::ZXSpectrum:
      // y7 y6 y5 y4 y3 y2 y1 y0 → y7 y6 y2 y1 y0 y5 y4 y3 within each 256.
      return (y & ~std::size_t{63}) | ((y & 7) << 3) | ((y >> 3) & 7);
  }
  return y;
}

Result<ScanOrder> ScanOrder::check(std::size_t height) const {
  switch (kind) {
    case ScanOrderKind::Linear:
      return *this;
    case ScanOrderKind::Interleaved:
      if (ways == 0) return Error{"an interleaved scan order needs at least 1 way"};
      return *this;
    case ScanOrderKind::ZXSpectrum:
      if (height % 64 != 0)
        return Error{
            "the ZX Spectrum scan order needs a height that is a multiple of 64 "
            "(the screen is 192 rows), not " +
            std::to_string(height)};
      return *this;
  }
  return *this;
}

Result<ScanOrder> scan_order_by_name(std::string_view name) {
  if (same_name(name, "linear")) return ScanOrder::linear();
  if (same_name(name, "zx-spectrum") || same_name(name, "zx")) return ScanOrder::zx_spectrum();
  constexpr std::string_view prefix = "interleave:";
  if (const std::size_t colon = name.find(':');
      colon != std::string_view::npos && same_name(name.substr(0, colon + 1), prefix)) {
    const std::string_view digits = name.substr(colon + 1);
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec == std::errc{} && end == digits.data() + digits.size() && n >= 1 && n <= 1 << 16)
      return ScanOrder::interleaved(n);
  }
  return Error{"unknown scan order '" + std::string(name) +
               "': expected linear, interleave:N (N from 1 to 65536) or zx-spectrum"};
}

Result<ImageLayout> make_layout(std::size_t width, std::size_t height, const PixelFormat& format,
                                std::size_t stride, ScanOrder order) {
  if (width == 0 || height == 0)
    return Error{"an image needs a width and height of at least 1, not " +
                 describe(width, height, format)};
  const std::size_t row = row_bytes(format, width);
  if (row == 0)
    return Error{"a row of " + describe(width, height, format) + " does not fit in memory"};
  if (stride == 0) stride = row;
  if (stride > kMaxImageBytes)
    return Error{"stride " + std::to_string(stride) + " is larger than the 64 GiB image limit"};
  if (stride < row)
    return Error{"stride " + std::to_string(stride) + " is smaller than a row of " +
                 std::to_string(width) + " " + std::string(format.name) + " pixels (" +
                 std::to_string(row) + " bytes)"};
  if (height - 1 > (kSizeMax - row) / stride || stride * (height - 1) + row > kMaxImageBytes)
    return Error{"an image of " + describe(width, height, format) + " with stride " +
                 std::to_string(stride) + " is larger than the 64 GiB limit"};
  Result<ScanOrder> checked = order.check(height);
  if (!checked) return checked.error();
  return ImageLayout{width, height, stride, format, order};
}

template <typename Byte>
Result<BasicImageView<Byte>> BasicImageView<Byte>::make(std::span<Byte> bytes,
                                                        const ImageLayout& layout,
                                                        const RgbSpace& space,
                                                        const Palette* palette) {
  Result<ImageLayout> checked =
      make_layout(layout.width, layout.height, layout.format, layout.stride, layout.order);
  if (!checked) return checked.error();
  if (bytes.size() < checked->size_bytes())
    return Error{"a buffer of " + std::to_string(bytes.size()) + " bytes is too small for " +
                 describe(layout.width, layout.height, layout.format) + " with stride " +
                 std::to_string(checked->stride) + " (" + std::to_string(checked->size_bytes()) +
                 " bytes needed)"};
  BasicImageView v;
  v.data_ = bytes.data();
  v.layout_ = *checked;
  v.space_ = std::make_shared<const RgbSpace>(space);
  v.palette_ = palette;
  return v;
}

template <typename Byte>
Result<BasicImageView<Byte>> BasicImageView<Byte>::crop(std::size_t x, std::size_t y, std::size_t w,
                                                        std::size_t h) const {
  if (layout_.order.kind != ScanOrderKind::Linear)
    return Error{"only a linear image can be cropped in place; convert it to linear order first"};
  if (w == 0 || h == 0 || x > width() || y > height() || w > width() - x || h > height() - y)
    return Error{"crop " + std::to_string(w) + "x" + std::to_string(h) + "+" + std::to_string(x) +
                 "+" + std::to_string(y) + " is not inside the " + std::to_string(width()) + "x" +
                 std::to_string(height()) + " image"};
  const std::size_t bit = x * layout_.format.bits_per_pixel;
  if (bit % 8 != 0)
    return Error{"a crop of " + std::string(layout_.format.name) +
                 " must start on a byte (x a "
                 "multiple of " +
                 std::to_string(8 / layout_.format.bits_per_pixel) + ")"};
  BasicImageView v = *this;
  v.data_ = data_ + y * layout_.stride + bit / 8;
  v.layout_.width = w;
  v.layout_.height = h;
  return v;
}

template class BasicImageView<std::byte>;
template class BasicImageView<const std::byte>;

Result<Image> Image::make(std::size_t width, std::size_t height, const PixelFormat& format,
                          std::size_t stride, ScanOrder order) {
  Result<ImageLayout> layout = make_layout(width, height, format, stride, order);
  if (!layout) return layout.error();
  return make(*layout);
}

// The storage covers whole strides so that the last row's padding exists
// too, as it would in a real frame buffer.
Result<Image> Image::allocate(const ImageLayout& layout, bool clear) {
  Result<ImageLayout> checked =
      make_layout(layout.width, layout.height, layout.format, layout.stride, layout.order);
  if (!checked) return checked.error();
  const std::size_t bytes = checked->stride * checked->height;
  Image image;
  image.layout_ = *checked;
  try {
    if (clear) {
      image.storage_.assign(bytes, std::byte{0});
    } else {
      image.storage_.resize(bytes);
      const std::size_t row = checked->row_bytes(), stride = checked->stride;
      if (stride > row)
        for (std::size_t y = 0; y < checked->height; ++y)
          std::memset(image.storage_.data() + y * stride + row, 0, stride - row);
    }
  } catch (const std::bad_alloc&) {
    return Error{"could not allocate " + std::to_string(bytes) + " bytes for a " +
                     describe(layout.width, layout.height, layout.format) + " image",
                 ErrorKind::System};
  }
  return image;
}

Result<Image> Image::make(const ImageLayout& layout) {
  return allocate(layout, true);
}

Result<Image> Image::make_for_overwrite(const ImageLayout& layout) {
  return allocate(layout, false);
}

ImageView Image::view() noexcept {
  ImageView v;
  v.data_ = storage_.data();
  v.layout_ = layout_;
  v.space_ = space_;
  v.palette_ = palette();
  return v;
}

ConstImageView Image::view() const noexcept {
  ConstImageView v;
  v.data_ = storage_.data();
  v.layout_ = layout_;
  v.space_ = space_;
  v.palette_ = palette();
  return v;
}

bool overlap_in_memory(const ConstImageView& a, const ConstImageView& b) noexcept {
  const std::byte *a0 = a.data(), *b0 = b.data();
  const std::size_t an = a.layout().size_bytes(), bn = b.layout().size_bytes();
  return std::less<>{}(a0, b0 + bn) && std::less<>{}(b0, a0 + an);
}

}  // namespace colourconv::fb
