#include "colourconv/fb/composite.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <utility>

#include "colourconv/fb/sample_rules.hpp"
#include "colourconv/name_table.hpp"
#include "detail/composite_kernels.hpp"
#include "detail/pixel_codec.hpp"
#include "detail/strips.hpp"

namespace colourconv::fb {

namespace {

// --- rectangles ----------------------------------------------------------------

struct Span1D {
  std::size_t bg_first = 0, fg_first = 0, length = 0;
};

// Where [offset, offset + fg_size) meets [0, bg_size).
Span1D overlap_1d(std::ptrdiff_t offset, std::size_t fg_size, std::size_t bg_size) {
  // Image sizes stay below 2^36 bytes (kMaxImageBytes), far inside
  // ptrdiff_t; an offset at or beyond either end misses before anything is
  // added to it (offset + fg_size could overflow).
  const auto fg_length = static_cast<std::ptrdiff_t>(fg_size);
  if (offset >= static_cast<std::ptrdiff_t>(bg_size) || offset <= -fg_length) return {};
  const auto fg_end = offset + fg_length;
  const std::ptrdiff_t first = std::max<std::ptrdiff_t>(offset, 0);
  const std::ptrdiff_t end = std::min<std::ptrdiff_t>(fg_end, static_cast<std::ptrdiff_t>(bg_size));
  if (end <= first) return {};
  return {static_cast<std::size_t>(first), static_cast<std::size_t>(first - offset),
          static_cast<std::size_t>(end - first)};
}

// Formats whose every channel has at most 8 bits (palettes hold 8-bit
// entries): their values are exact in an 8-bit working row.
bool fits_8_bits(const PixelFormat& f) {
  if (f.is_float()) return false;
  if (f.is_indexed()) return true;
  for (std::size_t i = 0; i < f.channel_count; ++i)
    if (f.fields[i].bits > 8) return false;
  return true;
}

// The 8-bit working form serves backgrounds whose result is stored
// pre-multiplied or opaque. A straight-alpha background divides the result's
// colour by its alpha on the way out, which would magnify the rounding of
// 8-bit pre-multiplied values (up to 127.5/α codes: (120, α 1) over
// transparent would come back (0, α 1)); those composite in float.
bool straight_alpha(const ImageDescription& bg) {
  const PixelFormat& f = bg.format;
  return f.alpha == AlphaKind::Straight ||
         (f.is_indexed() && bg.palette && bg.palette->has_alpha());
}

bool eight_bit_working(const PixelFormat& fg, const ImageDescription& bg) {
  return fits_8_bits(fg) && fits_8_bits(bg.format) && !straight_alpha(bg);
}

// --- one-row views of part of a row --------------------------------------------

// Pixels [x, x + w) of a row, as a view of whole bytes: sub-byte formats
// start at the byte holding pixel x, which is pixel `first` of the view.
struct Segment {
  std::size_t start = 0;   // the view's first pixel, in the image's row
  std::size_t first = 0;   // pixel x in the view
  std::size_t pixels = 0;  // the view's width: first + w
};

Segment segment(const PixelFormat& f, std::size_t x, std::size_t w) {
  std::size_t first = 0;
  if (f.packing == Packing::SubByte) first = x % (8u / f.bits_per_pixel);
  return {x - first, first, first + w};
}

std::size_t byte_of(const PixelFormat& f, std::size_t pixel) {
  return pixel * f.bits_per_pixel / 8;
}

template <typename Byte>
Result<BasicImageView<Byte>> row_view(Byte* row, const PixelFormat& f, const Segment& s,
                                      const RgbSpace& space, const Palette* palette) {
  Result<ImageLayout> layout = make_layout(s.pixels, 1, f);
  if (!layout) return layout.error();
  return BasicImageView<Byte>::make(std::span<Byte>(row + byte_of(f, s.start), layout->row_bytes()),
                                    *layout, space, palette);
}

// --- working rows ----------------------------------------------------------------

// Sample types of the two working forms.
template <typename T>
struct Working;
template <>
struct Working<std::uint8_t> {
  static constexpr const PixelFormat& straight = formats::RGBA8888;
  static constexpr const PixelFormat& pre = formats::RGBA8888_PRE;
  static constexpr std::string_view name = "general/u8";
};
template <>
struct Working<float> {
  static constexpr const PixelFormat& straight = formats::RGBA32F;
  static constexpr const PixelFormat& pre = formats::RGBA32F_PRE;
  static constexpr std::string_view name = "general/float";
};

template <typename T>
std::span<std::byte> as_bytes(std::vector<T>& v) {
  return {reinterpret_cast<std::byte*>(v.data()), v.size() * sizeof(T)};
}

// Alpha NaN → 0, clamped to 0–1; colour NaN → 0, ±Inf → ±FLT_MAX.
void clean(std::span<float> pixels) {
  for (std::size_t i = 0; i + 4 <= pixels.size(); i += 4) {
    float* p = &pixels[i];
    for (int c = 0; c < 3; ++c)
      p[c] = std::isnan(p[c]) ? 0.0f : std::clamp(p[c], -FLT_MAX, FLT_MAX);
    p[3] = std::isnan(p[3]) ? 0.0f : std::clamp(p[3], 0.0f, 1.0f);
  }
}

void transfer_colours(std::span<float> pixels, const TransferFunction& tf, bool decode) {
  for (std::size_t i = 0; i + 4 <= pixels.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c) {
      const double v = pixels[i + c];
      pixels[i + c] = static_cast<float>(decode ? tf.decode(v) : tf.encode(v));
    }
}

// A decoded row (straight or pre-multiplied as `pre` says) into the working
// form: pre-multiplied, in linear light if asked.
template <typename T>
void to_working(std::span<T> pixels, bool pre, const TransferFunction* linear) {
  if constexpr (std::is_same_v<T, float>) {
    clean(pixels);
    if (linear) {
      if (pre) unpremultiply_row(pixels);
      transfer_colours(pixels, *linear, true);
      premultiply_row(pixels);
      return;
    }
  }
  if (!pre) premultiply_row(pixels);
}

// The working form back to straight or pre-multiplied encoded values.
template <typename T>
void from_working(std::span<T> pixels, bool pre, const TransferFunction* linear) {
  if constexpr (std::is_same_v<T, float>) {
    if (linear) {
      unpremultiply_row(pixels);
      transfer_colours(pixels, *linear, false);
      if (pre) premultiply_row(pixels);
      return;
    }
  }
  if (!pre) unpremultiply_row(pixels);
}

template <typename T>
void apply_opacity(std::span<T> pixels, double opacity) {
  if (opacity == 1) return;
  if constexpr (std::is_same_v<T, float>) {
    const auto o = static_cast<float>(opacity);
    for (float& v : pixels) v *= o;
  } else {
    // round(c·opacity), halves up; c·opacity ≤ 255 keeps it a byte.
    for (std::uint8_t& v : pixels) v = static_cast<std::uint8_t>(v * opacity + 0.5);
  }
}

// The foreground, row by row, in the working form: `fill(y, out)` writes the
// w pixels of the foreground that land on bg row y.
template <typename T>
using ForegroundRows = std::function<Result<bool>(std::size_t y, std::span<T> out)>;

// Copies the segment's pixels (view pixels [first, pixels)) from `from`, a
// row of `f` laid out as the segment's view, to their places in the image
// row `to`, except those marked in `keep`; nothing else of `to` is written.
// Whole bytes are copied; sub-byte pixels go through the format's codec: the
// view starts on a byte, so the segment of `to` is unpacked as a row of its
// own, the changed pixels replaced, and packed back (which keeps the bits
// after its last pixel).
void copy_changed(const PixelFormat& f, const std::byte* from, std::byte* to, const Segment& s,
                  const std::vector<bool>& keep) {
  const std::size_t bits = f.bits_per_pixel;
  if (bits >= 8) {
    const std::size_t bytes = bits / 8;
    for (std::size_t i = s.first; i < s.pixels; ++i)
      if (!keep[i]) std::memcpy(to + (s.start + i) * bytes, from + i * bytes, bytes);
    return;
  }
  const detail::RowCodec& codec = detail::row_codec(f);
  std::byte* segment = to + s.start * bits / 8;
  if (f.is_indexed()) {
    std::vector<std::uint8_t> old_indices(s.pixels), new_indices(s.pixels);
    codec.unpack_indices(f, segment, s.pixels, old_indices.data());
    codec.unpack_indices(f, from, s.pixels, new_indices.data());
    for (std::size_t i = s.first; i < s.pixels; ++i)
      if (!keep[i]) old_indices[i] = new_indices[i];
    codec.pack_indices(f, old_indices.data(), s.pixels, segment);
    return;
  }
  std::vector<std::uint32_t> old_codes(4 * s.pixels), new_codes(4 * s.pixels);
  codec.unpack_integer(f, nullptr, segment, s.pixels, old_codes.data());
  codec.unpack_integer(f, nullptr, from, s.pixels, new_codes.data());
  for (std::size_t i = s.first; i < s.pixels; ++i)
    if (!keep[i]) std::copy_n(&new_codes[4 * i], 4, &old_codes[4 * i]);
  codec.pack_integer(f, detail::integer_bits(f), old_codes.data(), s.pixels, segment);
}

// Composites the rows [first_row, first_row + rows.height()) of a
// background (rows.row(0) is its row first_row) that fall in the area.
using RowsRunner = std::function<Result<bool>(const ImageView& rows, std::size_t first_row)>;

// The general path, its plans built once for every row of every call.
template <typename T>
Result<RowsRunner> general(ForegroundRows<T> fg_rows, const ImageDescription& bg,
                           const CompositeReport& area, const CompositeOptions& o) {
  const PixelFormat bf = bg.format;
  const bool bg_pre = bf.alpha == AlphaKind::Premultiplied;
  const PixelFormat& in_format = bg_pre ? Working<T>::pre : Working<T>::straight;
  const bool linear = o.domain == Domain::Linear;
  const Segment s = segment(bf, area.x, area.width);
  // The plans into the working form and back.
  const ImageDescription working{in_format, bg.space, nullptr};
  Result<Pipeline> decode = Pipeline::make(bg, working, o.convert);
  if (!decode) return decode.error();
  Result<Pipeline> encode = Pipeline::make(working, bg, o.convert);
  if (!encode) return encode.error();

  // One row: false, and `error` set, where a conversion fails.
  struct Buffers {
    std::vector<T> fg, in, out;
    std::vector<std::byte> encoded;
    std::vector<bool> keep;
  };
  const auto composite_one_row = [=, decode = std::move(*decode), encode = std::move(*encode)](
                                     std::byte* bg_row_bytes, std::size_t y,
                                     Buffers& b) -> Result<bool> {
    const RunOptions one_thread{1, nullptr};
    const RgbSpace& space = bg.space;
    const TransferFunction* tf = linear ? &space.transfer : nullptr;
    Result<bool> got = fg_rows(y, b.fg);
    if (!got) return got.error();

    Result<ConstImageView> bg_row =
        row_view<const std::byte>(bg_row_bytes, bf, s, space, bg.palette.get());
    if (!bg_row) return bg_row.error();
    Result<ImageView> in_view =
        row_view(as_bytes(b.in).data(), in_format, {0, 0, s.pixels}, space, nullptr);
    if (!in_view) return in_view.error();
    Result<ConvertReport> decoded = convert(decode, *bg_row, *in_view, one_thread);
    if (!decoded) return decoded.error();
    to_working(std::span<T>(b.in), bg_pre, tf);

    b.out = b.in;
    composite_row(o.op, b.fg, std::span<T>(b.out).subspan(4 * s.first));
    bool any = false;
    for (std::size_t i = s.first; i < s.pixels; ++i) {
      b.keep[i] = std::equal(&b.out[4 * i], &b.out[4 * i + 4], &b.in[4 * i]);
      any = any || !b.keep[i];
    }
    if (!any) return true;

    from_working(std::span<T>(b.out), bg_pre, tf);
    Result<ImageView> out_view =
        row_view(as_bytes(b.out).data(), in_format, {0, 0, s.pixels}, space, nullptr);
    Result<ImageView> encoded_view =
        row_view(b.encoded.data(), bf, {0, 0, s.pixels}, space, bg.palette.get());
    if (!out_view) return out_view.error();
    if (!encoded_view) return encoded_view.error();
    Result<ConvertReport> written = convert(encode, *out_view, *encoded_view, one_thread);
    if (!written) return written.error();
    copy_changed(bf, b.encoded.data(), bg_row_bytes, s, b.keep);
    return true;
  };

  // Rows are independent: strips of them run on the workers, and a failure
  // is reported for the first failing row, whatever the thread count.
  return RowsRunner([=](const ImageView& rows, std::size_t first_row) -> Result<bool> {
    const std::size_t y0 = std::max(area.y, first_row),
                      y1 = std::min(area.y + area.height, first_row + rows.height());
    if (y0 >= y1) return true;
    const std::size_t rows_per_strip = detail::strip_rows(s.pixels);
    const std::size_t strips = (y1 - y0 + rows_per_strip - 1) / rows_per_strip;
    std::mutex failure_mutex;
    std::optional<std::pair<std::size_t, Error>> failure;
    detail::run_strips(strips, o.convert.threads, [&](std::size_t begin, std::size_t end) {
      Buffers b{std::vector<T>(4 * area.width), std::vector<T>(4 * s.pixels),
                std::vector<T>(4 * s.pixels), std::vector<std::byte>(row_bytes(bf, s.pixels)),
                std::vector<bool>(s.pixels)};
      const std::size_t first = y0 + begin * rows_per_strip,
                        last = std::min(y1, y0 + end * rows_per_strip);
      for (std::size_t y = first; y < last; ++y) {
        Result<bool> done = composite_one_row(rows.row(y - first_row), y, b);
        if (done) continue;
        const std::lock_guard lock(failure_mutex);
        if (!failure || y < failure->first) failure.emplace(y, done.error());
        return;
      }
    });
    if (failure) return failure->second;
    return true;
  });
}

// The foreground image's rows in the working form: its pixels
// [fx, fx + w) of row y − oy, converted into bg's space.
template <typename T>
ForegroundRows<T> image_rows(const ConstImageView& fg, const RgbSpace& space, std::size_t fx,
                             std::size_t fy_minus_y0, std::size_t w, const CompositeOptions& o) {
  const PixelFormat& ff = fg.format();
  const bool fg_pre = ff.alpha == AlphaKind::Premultiplied;
  const Segment s = segment(ff, fx, w);
  const bool linear = o.domain == Domain::Linear;
  const PixelFormat& working = fg_pre ? Working<T>::pre : Working<T>::straight;
  // Built once for every row; a failure is reported by the first row.
  Result<Pipeline> plan =
      Pipeline::make(ImageDescription::of(fg), {working, space, nullptr}, o.convert);
  return [=](std::size_t y, std::span<T> out) -> Result<bool> {
    if (!plan) return plan.error();
    const std::size_t fy = y + fy_minus_y0;
    Result<ConstImageView> fg_row =
        row_view<const std::byte>(fg.row(fy), ff, s, fg.space(), fg.palette());
    if (!fg_row) return fg_row.error();
    // Called from several workers at once: each call has its own row.
    std::vector<T> buffer(4 * s.pixels);
    Result<ImageView> view =
        row_view(as_bytes(buffer).data(), working, {0, 0, s.pixels}, space, nullptr);
    if (!view) return view.error();
    Result<ConvertReport> done = convert(*plan, *fg_row, *view, {1, nullptr});
    if (!done) return done.error();
    const std::span<T> pixels = std::span<T>(buffer).subspan(4 * s.first);
    to_working(pixels, fg_pre, linear ? &space.transfer : nullptr);
    apply_opacity(pixels, o.opacity);
    std::copy(pixels.begin(), pixels.end(), out.begin());
    return true;
  };
}

template <typename T>
ForegroundRows<T> colour_rows(const RgbaF& colour, const RgbSpace& space, std::size_t w,
                              const CompositeOptions& o) {
  std::array<T, 4> pixel;
  if constexpr (std::is_same_v<T, float>) {
    RgbaF c = colour;
    if (o.domain == Domain::Linear) {
      const TransferFunction& tf = space.transfer;
      c.r = static_cast<float>(tf.decode(c.r)), c.g = static_cast<float>(tf.decode(c.g)),
      c.b = static_cast<float>(tf.decode(c.b));
    }
    c = premultiply(c);
    pixel = {c.r, c.g, c.b, c.a};
  } else {
    const auto code = [](float v) { return static_cast<std::uint8_t>(float_to_code(v, 8)); };
    const Rgba8 c =
        premultiply(Rgba8{code(colour.r), code(colour.g), code(colour.b), code(colour.a)});
    pixel = {c.r, c.g, c.b, c.a};
  }
  auto row = std::make_shared<std::vector<T>>(4 * w);
  for (std::size_t x = 0; x < w; ++x) std::copy(pixel.begin(), pixel.end(), row->begin() + 4 * x);
  apply_opacity(std::span<T>(*row), o.opacity);
  return [row](std::size_t, std::span<T> out) -> Result<bool> {
    std::copy(row->begin(), row->end(), out.begin());
    return true;
  };
}

Error bad_opacity(double opacity) {
  return Error{"opacity " + std::to_string(opacity) + " is not a number from 0 to 1"};
}

}  // namespace

// --- names -------------------------------------------------------------------------

// Ours (Porter & Duff's, with "over" listed for src-over), then other tools'
// names for the same operators: ImageMagick's -compose names (In, Out, Atop,
// Copy) and the W3C canvas's globalCompositeOperation (source-over,
// destination-in, copy, …).
constexpr std::array<NameEntry<CompositeOperator>, 13> kOperatorAliases{{
    {"in", CompositeOperator::SrcIn, true},
    {"out", CompositeOperator::SrcOut, true},
    {"atop", CompositeOperator::SrcAtop, true},
    {"copy", CompositeOperator::Src, true},
    {"source-over", CompositeOperator::SrcOver, true},
    {"source-in", CompositeOperator::SrcIn, true},
    {"source-out", CompositeOperator::SrcOut, true},
    {"source-atop", CompositeOperator::SrcAtop, true},
    {"destination", CompositeOperator::Dst, true},
    {"destination-over", CompositeOperator::DstOver, true},
    {"destination-in", CompositeOperator::DstIn, true},
    {"destination-out", CompositeOperator::DstOut, true},
    {"destination-atop", CompositeOperator::DstAtop, true},
}};
constexpr std::size_t kOperatorNameCount = std::size(kPorterDuff) + 1 + kOperatorAliases.size();
constexpr auto kOperatorNames = [] {
  std::array<NameEntry<CompositeOperator>, kOperatorNameCount> entries{};
  std::size_t n = 0;
  for (const PorterDuff& p : kPorterDuff) entries[n++] = {p.name, p.op};
  entries[n++] = {"over", CompositeOperator::SrcOver};
  for (const NameEntry<CompositeOperator>& a : kOperatorAliases) entries[n++] = a;
  return NameTable<CompositeOperator, kOperatorNameCount>("compositing operator", entries);
}();

Result<CompositeOperator> composite_operator_by_name(std::string_view name) {
  return kOperatorNames.parse(name);
}

std::string_view composite_operator_name(CompositeOperator op) noexcept {
  return kOperatorNames.name(op);
}

std::vector<std::string> composite_operator_names() {
  return kOperatorNames.names();
}

// --- rows --------------------------------------------------------------------------

void composite_row(CompositeOperator op, std::span<const float> fg, std::span<float> bg) noexcept {
  const std::size_t n = std::min(fg.size(), bg.size()) / 4;
  for (std::size_t i = 0; i < n; ++i) {
    const float* a = &fg[4 * i];
    float* b = &bg[4 * i];
    const RgbaF r = composite(op, RgbaF{a[0], a[1], a[2], a[3]}, RgbaF{b[0], b[1], b[2], b[3]});
    b[0] = r.r, b[1] = r.g, b[2] = r.b, b[3] = r.a;
  }
}

void composite_row(CompositeOperator op, std::span<const std::uint8_t> fg,
                   std::span<std::uint8_t> bg) noexcept {
  const std::size_t n = std::min(fg.size(), bg.size()) / 4;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* a = &fg[4 * i];
    std::uint8_t* b = &bg[4 * i];
    const Rgba8 r = composite(op, Rgba8{a[0], a[1], a[2], a[3]}, Rgba8{b[0], b[1], b[2], b[3]});
    b[0] = r.r, b[1] = r.g, b[2] = r.b, b[3] = r.a;
  }
}

// --- images ------------------------------------------------------------------------

// The general path in the 8-bit working form or in float, `path` set to its
// name; rows(T{}) makes the foreground's rows in that form.
template <class MakeRows>
Result<RowsRunner> general_path(bool eight_bit, const MakeRows& rows, const ImageDescription& bg,
                                const CompositeReport& area, const CompositeOptions& o,
                                std::string& path) {
  if (eight_bit) {
    path = std::string(Working<std::uint8_t>::name);
    return general<std::uint8_t>(rows(std::uint8_t{}), bg, area, o);
  }
  path = std::string(Working<float>::name);
  return general<float>(rows(float{}), bg, area, o);
}

struct Compositor::Impl {
  CompositeReport report;
  ImageDescription bg;
  std::size_t width = 0, height = 0;
  ConstImageView fg;  // empty for a colour
  RowsRunner run;     // null when nothing overlaps
};

Result<Compositor> Compositor::make(ConstImageView fg, const ImageDescription& bg,
                                    std::size_t bg_width, std::size_t bg_height,
                                    const CompositeOptions& o) {
  if (!(o.opacity >= 0 && o.opacity <= 1)) return bad_opacity(o.opacity);
  if (fg.width() == 0 || bg_width == 0)
    return Error{"composite needs two images, and one of them is empty"};
  auto impl = std::make_shared<Impl>();
  impl->bg = bg, impl->width = bg_width, impl->height = bg_height, impl->fg = fg;
  const Span1D sx = overlap_1d(o.x, fg.width(), bg_width);
  const Span1D sy = overlap_1d(o.y, fg.height(), bg_height);
  impl->report = {"none", sx.bg_first, sy.bg_first, sx.length, sy.length};
  if (sx.length == 0 || sy.length == 0) {
    impl->report = {"none", 0, 0, 0, 0};
    return Compositor(std::move(impl));
  }
  const bool encoded = o.domain == Domain::Encoded || bg.space.transfer.is_linear();
  // Onto a straight-alpha background the kernel is the float route in
  // encoded values (in linear light a pre-multiplied foreground is
  // un-pre-multiplied and pre-multiplied again on the way).
  const bool straight_bg = bg.format.has_alpha() && bg.format.alpha != AlphaKind::Premultiplied;
  if (o.fast_paths && o.opacity == 1 && encoded && (!straight_bg || o.domain == Domain::Encoded) &&
      same_encoding(fg.space(), bg.space)) {
    if (auto fast = detail::find_composite_kernel(o.op, fg.format(), bg.format, o.simd)) {
      const unsigned threads = o.convert.threads;
      const detail::CompositePath kernel = *fast;
      const std::size_t bg_bytes = bg.format.bits_per_pixel / 8;
      impl->run = [fg, sx, sy, threads, kernel, bg_bytes](const ImageView& rows,
                                                          std::size_t first_row) -> Result<bool> {
        const std::size_t y0 = std::max(sy.bg_first, first_row),
                          y1 = std::min(sy.bg_first + sy.length, first_row + rows.height());
        if (y0 >= y1) return true;
        const std::size_t rows_per_strip = detail::strip_rows(sx.length);
        const std::size_t strips = (y1 - y0 + rows_per_strip - 1) / rows_per_strip;
        detail::run_strips(strips, threads, [&](std::size_t begin, std::size_t end) {
          for (std::size_t y = y0 + begin * rows_per_strip;
               y < std::min(y1, y0 + end * rows_per_strip); ++y)
            kernel(fg.row(y - sy.bg_first + sy.fg_first) + 4 * sx.fg_first,
                   rows.row(y - first_row) + bg_bytes * sx.bg_first, sx.length);
        });
        return true;
      };
      impl->report.path = fast->name;
      return Compositor(std::move(impl));
    }
  }
  // fy = y − bg_first + fg_first; kept as an unsigned difference that wraps back.
  const std::size_t fy_minus_y = sy.fg_first - sy.bg_first;
  // One predicate for the fast path and the 8-bit general path: encoded
  // values, or linear light where bg's transfer function is the identity.
  Result<RowsRunner> run = general_path(
      encoded && eight_bit_working(fg.format(), bg),
      [&]<class T>(T) {
        return image_rows<T>(fg, bg.space, sx.fg_first, fy_minus_y, sx.length, o);
      },
      bg, impl->report, o, impl->report.path);
  if (!run) return run.error();
  impl->run = std::move(*run);
  return Compositor(std::move(impl));
}

Result<Compositor> Compositor::make(const RgbaF& colour, const ImageDescription& bg,
                                    std::size_t bg_width, std::size_t bg_height,
                                    const CompositeOptions& o) {
  if (!(o.opacity >= 0 && o.opacity <= 1)) return bad_opacity(o.opacity);
  const auto unit = [](float v) { return v >= 0 && v <= 1; };  // NaN fails
  if (!unit(colour.r) || !unit(colour.g) || !unit(colour.b) || !unit(colour.a))
    return Error{"a colour to composite needs R, G, B and alpha from 0 to 1"};
  if (bg_width == 0) return Error{"composite needs a background image, and it is empty"};
  auto impl = std::make_shared<Impl>();
  impl->bg = bg, impl->width = bg_width, impl->height = bg_height;
  impl->report = {"", 0, 0, bg_width, bg_height};
  const bool eight_bit = (o.domain == Domain::Encoded || bg.space.transfer.is_linear()) &&
                         fits_8_bits(bg.format) && !straight_alpha(bg);
  Result<RowsRunner> run = general_path(
      eight_bit, [&]<class T>(T) { return colour_rows<T>(colour, bg.space, bg_width, o); }, bg,
      impl->report, o, impl->report.path);
  if (!run) return run.error();
  impl->run = std::move(*run);
  return Compositor(std::move(impl));
}

Result<bool> Compositor::run(const ImageView& rows, std::size_t first_row) const {
  const Impl& c = *impl_;
  if (!(rows.format() == c.bg.format) || !same_encoding(rows.space(), c.bg.space) ||
      rows.width() != c.width || first_row > c.height || rows.height() > c.height - first_row)
    return Error{
        "rows " + std::to_string(first_row) + " to " + std::to_string(first_row + rows.height()) +
        " of a " + std::to_string(rows.width()) + "-pixel " + std::string(rows.format().name) +
        " image do not belong to the " + std::to_string(c.width) + "×" + std::to_string(c.height) +
        " " + std::string(c.bg.format.name) + " background this composite was made for"};
  if (c.fg.width() != 0 && overlap_in_memory(c.fg, rows))
    return Error{"the foreground and background images overlap in memory"};
  if (!c.run) return true;
  return c.run(rows, first_row);
}

const CompositeReport& Compositor::report() const noexcept {
  return impl_->report;
}

Result<CompositeReport> composite(ConstImageView fg, ImageView bg, const CompositeOptions& o) {
  Result<Compositor> c = Compositor::make(fg, ImageDescription::of(bg), bg.width(), bg.height(), o);
  if (!c) return c.error();
  if (Result<bool> done = c->run(bg, 0); !done) return done.error();
  return c->report();
}

Result<CompositeReport> composite(const RgbaF& colour, ImageView bg, const CompositeOptions& o) {
  Result<Compositor> c =
      Compositor::make(colour, ImageDescription::of(bg), bg.width(), bg.height(), o);
  if (!c) return c.error();
  if (Result<bool> done = c->run(bg, 0); !done) return done.error();
  return c->report();
}

}  // namespace colourconv::fb
