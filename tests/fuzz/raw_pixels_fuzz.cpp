// Raw frame-buffer bytes of every pixel format and any stride, decoded and
// encoded through fb::convert as `image --raw` does: the first bytes pick
// the source and destination formats, the width, height and padding; the
// rest are the pixels (zeros where they run out). Each conversion runs on
// the general plan and on the fast paths at the best SIMD target and the
// scalar one: the same bytes, whatever the input (NaN and ±Inf floats
// included).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/palette.hpp"
#include "fuzz_check.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace colourconv;
using namespace colourconv::fb;

Image converted(const ConstImageView& src, const PixelFormat& to, const Palette* palette,
                bool fast_paths, SimdLevel simd) {
  Result<Image> dst = Image::make(src.width(), src.height(), to);
  fuzz::check(dst.ok(), "a small destination can be made");
  if (palette != nullptr) dst->set_palette(*palette);
  ConvertOptions options;
  options.threads = 1;
  options.fast_paths = fast_paths;
  options.simd = simd;
  Result<ConvertReport> r = convert(src, dst->view(), options);
  if (!r) {
    fuzz::check_one_line(r.error());
    return Image();
  }
  return std::move(*dst);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const std::span<const PixelFormat> formats = pixel_formats();
  const PixelFormat& from = formats[in.pick(formats.size())];
  const PixelFormat& to = formats[in.pick(formats.size())];
  const std::size_t width = 1 + in.byte() % 40, height = 1 + in.byte() % 6;
  const std::size_t padding = in.byte() % 9;
  // A palette of 1–256 entries for indexed ends, from the input.
  std::vector<Rgba8> entries(1 + in.byte());
  for (Rgba8& e : entries) e = {in.byte(), in.byte(), in.byte(), in.byte()};
  Result<Palette> palette = Palette::make(entries);
  fuzz::check(palette.ok(), "1–256 entries make a palette");

  Result<ImageLayout> layout = make_layout(width, height, from, row_bytes(from, width) + padding);
  fuzz::check(layout.ok(), "a small layout is valid");
  std::vector<std::byte> bytes(layout->stride * height);
  const std::span<const std::uint8_t> rest = in.rest();
  std::memcpy(bytes.data(), rest.data(), std::min(rest.size(), bytes.size()));
  Result<ConstImageView> src =
      ConstImageView::make(bytes, *layout, sRGB_space(), from.is_indexed() ? &*palette : nullptr);
  fuzz::check(src.ok(), "the view fits its bytes");

  const Palette* to_palette = to.is_indexed() ? &*palette : nullptr;
  const Image general = converted(*src, to, to_palette, false, SimdLevel::Best);
  const Image best = converted(*src, to, to_palette, true, SimdLevel::Best);
  const Image scalar = converted(*src, to, to_palette, true, SimdLevel::Scalar);
  fuzz::check(general.bytes().size() == best.bytes().size() &&
                  general.bytes().size() == scalar.bytes().size(),
              "every route succeeds or fails alike");
  if (best.bytes().empty()) return 0;  // every route refused the pair
  fuzz::check(std::memcmp(general.bytes().data(), best.bytes().data(), best.bytes().size()) == 0,
              "the fast paths write the general plan's bytes");
  fuzz::check(std::memcmp(best.bytes().data(), scalar.bytes().data(), best.bytes().size()) == 0,
              "the best SIMD target writes the scalar target's bytes");
  return 0;
}
