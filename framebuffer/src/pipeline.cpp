#include "colourconv/fb/pipeline.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <mutex>
#include <optional>

#include "colourconv/conversion/transform.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/sample_rules.hpp"
#include "detail/fast_paths.hpp"
#include "detail/format_table.hpp"
#include "detail/pixel_codec.hpp"
#include "detail/strips.hpp"
#include "detail/transform_kernels.hpp"

namespace colourconv::fb {

namespace {

constexpr int kR = 0, kG = 1, kB = 2, kA = 3;

enum class Route : std::uint8_t {
  Fast,
  Indices,
  Integer,
  IndicesBy8BitCodes,
  Transform8,
  Transform16,
  Float
};

enum class OpKind : std::uint8_t { Unpremultiply, Transform, Luma, Premultiply };

std::string_view op_name(OpKind op) noexcept {
  switch (op) {
    case OpKind::Unpremultiply:
      return "unpremultiply";
    case OpKind::Transform:
      return "transform";
    case OpKind::Luma:
      return "luma";
    case OpKind::Premultiply:
      return "premultiply";
  }
  return "";
}

ColourSpace as_colour_space(const RgbSpace& s) {
  ColourSpace c;
  c.kind = SpaceKind::RGB;
  c.name = s.name;
  c.rgb = s;
  return c;
}

// The alpha a source's colours carry: an indexed image's palette entries
// are straight (as PNG's tRNS is).
AlphaKind source_alpha(const PixelFormat& f) noexcept {
  return f.is_indexed() ? AlphaKind::Straight : f.alpha;
}

// Whether every colour field (R, G, B or grey) is an 8-bit sample, so that
// decoding gives exactly code / 255.
bool eight_bit_colour(const PixelFormat& f) noexcept {
  for (std::size_t i = 0; i < f.channel_count; ++i) {
    const Channel c = f.fields[i].channel;
    if ((c == Channel::R || c == Channel::G || c == Channel::B || c == Channel::Grey) &&
        f.fields[i].bits != 8)
      return false;
  }
  return true;
}

std::string dims(std::size_t w, std::size_t h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// The samples of a 16-bit RGB pixel for Route::Transform16: byte offsets
// of R, G, B in the source, and for each destination sample its source (0–2
// the converted R, G, B, kFromSource + o the source's sample at byte o, the
// alpha; kOpaque 65535) and its byte offset.
struct Rgb16Layout {
  static constexpr std::uint8_t kFromSource = 4, kOpaque = 0xFF;
  std::size_t in_bytes = 6, out_bytes = 6, samples = 3;
  std::array<std::uint8_t, 3> source_rgb{};
  std::array<std::uint8_t, 4> from{}, offset{};
};

bool rgb16_samples(const PixelFormat& f) noexcept {
  if (f.packing != Packing::Bytes || f.sample != SampleType::Unsigned || !f.is_rgb() ||
      f.alpha == AlphaKind::Premultiplied || (f.channel_count != 3 && f.channel_count != 4))
    return false;
  for (std::size_t i = 0; i < f.channel_count; ++i)
    if (f.fields[i].bits != 16) return false;
  return true;
}

std::optional<Rgb16Layout> rgb16_layout(const PixelFormat& src, const PixelFormat& dst) {
  if (!rgb16_samples(src) || !rgb16_samples(dst)) return std::nullopt;
  Rgb16Layout l;
  l.in_bytes = src.bytes_per_pixel(), l.out_bytes = dst.bytes_per_pixel();
  l.samples = dst.channel_count;
  constexpr Channel kRGB[3] = {Channel::R, Channel::G, Channel::B};
  for (std::size_t c = 0; c < 3; ++c)
    l.source_rgb[c] = static_cast<std::uint8_t>(src.field(kRGB[c])->shift / 8);
  for (std::size_t j = 0; j < dst.channel_count; ++j) {
    const ChannelField& d = dst.fields[j];
    l.offset[j] = static_cast<std::uint8_t>(d.shift / 8);
    l.from[j] = Rgb16Layout::kOpaque;
    for (std::uint8_t c = 0; c < 3; ++c)
      if (d.channel == kRGB[c]) l.from[j] = c;
    if (d.channel == Channel::A)
      if (const ChannelField* a = src.field(Channel::A))
        l.from[j] = static_cast<std::uint8_t>(Rgb16Layout::kFromSource + a->shift / 8);
  }
  return l;
}

// A 16-bit sample; pixel_format.hpp stores them little-endian.
std::uint16_t sample16(const std::byte* p) noexcept {
  static_assert(std::endian::native == std::endian::little);
  std::uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}

// Working storage of one strip's rows, grown on first use.
struct Scratch {
  std::vector<std::uint16_t> rgb16_in, rgb16_out;
  std::vector<float> rgba, rgb_in, rgb_out;
  std::vector<std::uint32_t> codes;
  std::vector<std::uint8_t> indices;
  std::vector<std::byte> rgb888;
};

}  // namespace

struct Pipeline::Plan {
  ImageDescription src, dst;
  PipelineOptions options;
  Route route = Route::Float;
  std::string path;

  const detail::RowCodec* unpack = nullptr;
  const detail::RowCodec* pack = nullptr;
  std::array<int, 4> integer_bits{};

  // Route::Fast
  detail::FastPath fast;
  // Route::Float: the ops in order, and what they need.
  std::vector<OpKind> ops;
  bool keep_emissive = false;
  std::optional<Transform> transform;
  // When the transform is the first op and the source's colour samples are
  // codes of at most 8 bits: for R, G and B, code → the linear value the
  // transform decodes it to (Transform::decode_sample), so that no sample
  // is decoded twice; code_scale turns a sample back into its code. Empty
  // otherwise.
  std::array<std::vector<float>, 3> decoded_codes;
  std::array<float, 3> code_scale{};
  std::array<double, 3> luma_weights{};
  bool linear_luma = true;
  std::optional<NearestColour> nearest;
  // Route::IndicesBy8BitCodes: the plan of the source to RGB888.
  std::shared_ptr<const Plan> to_rgb888;
  // Route::Transform8: 8-bit RGB to 8-bit RGB through `transform` alone.
  detail::Transform8Path transform8;
  // Route::Transform16: 16-bit RGB to 16-bit RGB through `transform` alone.
  Rgb16Layout rgb16;

  // One row of `width` pixels; the x of an index beyond the source's
  // palette, or kAllIndicesValid.
  std::size_t row(const std::byte* in, std::byte* out, std::size_t width,
                  Scratch& s) const noexcept;
  std::size_t float_row(const std::byte* in, std::byte* out, std::size_t width,
                        Scratch& s) const noexcept;
};

ImageDescription ImageDescription::of(const ConstImageView& view) {
  ImageDescription d{view.format(), view.space(), nullptr};
  if (view.palette() != nullptr) d.palette = std::make_shared<const Palette>(*view.palette());
  return d;
}

namespace {

// The plan before its replacements: the ops a conversion needs, each one
// kept only where it changes something.
std::vector<OpKind> needed_ops(const ImageDescription& src, const ImageDescription& dst) {
  const PixelFormat &sf = src.format, &df = dst.format;
  const AlphaKind in_alpha = source_alpha(sf);
  std::vector<OpKind> ops;
  if (in_alpha == AlphaKind::Premultiplied) ops.push_back(OpKind::Unpremultiply);
  if (!same_encoding(src.space, dst.space)) ops.push_back(OpKind::Transform);
  if (!sf.is_grey() && df.is_grey()) ops.push_back(OpKind::Luma);
  // Pre-multiplying an opaque source changes nothing.
  if (df.alpha == AlphaKind::Premultiplied && in_alpha != AlphaKind::None)
    ops.push_back(OpKind::Premultiply);
  // Unpremultiply then premultiply with nothing between: the identity.
  for (std::size_t i = 0; i + 1 < ops.size(); ++i)
    if (ops[i] == OpKind::Unpremultiply && ops[i + 1] == OpKind::Premultiply) {
      ops.erase(ops.begin() + static_cast<std::ptrdiff_t>(i),
                ops.begin() + static_cast<std::ptrdiff_t>(i + 2));
      break;
    }
  return ops;
}

Result<bool> check_description(const ImageDescription& d, bool destination) {
  const PixelFormat& f = d.format;
  if (!f.is_indexed()) return true;
  if (d.palette == nullptr || d.palette->empty()) {
    if (!destination) return Error{"the " + std::string(f.name) + " source has no palette"};
    return Error{"converting to " + std::string(f.name) +
                 " needs a palette for the destination (a named or loaded palette, or "
                 "quantisation)"};
  }
  if (destination && d.palette->size() > (std::size_t{1} << f.bits_per_pixel))
    return Error{"a palette of " + std::to_string(d.palette->size()) + " entries does not fit " +
                 std::string(f.name) + ", which holds " +
                 std::to_string(std::size_t{1} << f.bits_per_pixel)};
  return true;
}

}  // namespace

namespace {

// Plan::decoded_codes, where it applies: the unpacked sample of each code
// (code_to_float, as the unpack table makes it) must come back to its code.
void tabulate_decoding(Pipeline::Plan& plan) {
  const std::array<int, 4>& bits = plan.integer_bits;
  if (plan.src.format.is_float() || plan.ops.empty() || plan.ops.front() != OpKind::Transform ||
      !plan.transform->matrix_path())
    return;
  std::array<std::vector<float>, 3> tables;
  for (int i = 0; i < 3; ++i) {
    if (bits[i] > 8) return;
    const std::uint32_t max = (1u << bits[i]) - 1;
    const auto scale = static_cast<float>(max);
    for (std::uint32_t c = 0; c <= max; ++c) {
      const float v = code_to_float(c, bits[i]);
      if (static_cast<std::uint32_t>(v * scale + 0.5f) != c) return;
      tables[i].push_back(plan.transform->decode_sample(v));
    }
    plan.code_scale[i] = scale;
  }
  plan.decoded_codes = std::move(tables);
}

}  // namespace

Result<Pipeline> Pipeline::make(const ConstImageView& src, const ConstImageView& dst,
                                const PipelineOptions& options) {
  return make(ImageDescription::of(src), ImageDescription::of(dst), options);
}

Result<Pipeline> Pipeline::make(const ImageDescription& src, const ImageDescription& dst,
                                const PipelineOptions& options) {
  if (Result<bool> ok = check_description(src, false); !ok) return ok.error();
  if (Result<bool> ok = check_description(dst, true); !ok) return ok.error();
  auto plan = std::make_shared<Plan>();
  plan->src = src, plan->dst = dst, plan->options = options;
  if (!src.format.is_indexed()) plan->src.palette = nullptr;
  if (!dst.format.is_indexed()) plan->dst.palette = nullptr;
  const PixelFormat &sf = src.format, &df = dst.format;
  plan->unpack = &detail::row_codec(sf);
  plan->pack = &detail::row_codec(df);
  plan->integer_bits = detail::integer_bits(sf);
  plan->ops = needed_ops(src, dst);
  const bool no_ops = plan->ops.empty();

  // Replacements of the whole plan, most specific first.
  if (options.fast_paths && no_ops && !sf.is_indexed() && !df.is_indexed())
    if (std::optional<detail::FastPath> fast = detail::find_fast_path(sf, df, options.simd)) {
      plan->route = Route::Fast;
      plan->fast = std::move(*fast);
      plan->path = plan->fast.name;
      return Pipeline(std::move(plan));
    }
  if (sf.is_indexed() && df.is_indexed() && *src.palette == *dst.palette) {
    plan->route = Route::Indices;
    plan->path = "general/indices";
    return Pipeline(std::move(plan));
  }
  // Float decode and encode of unsigned codes cancel: the samples stay integers.
  if (no_ops && !sf.is_float() && !df.is_float() && !df.is_indexed()) {
    plan->route = Route::Integer;
    plan->path = "general/integer";
    return Pipeline(std::move(plan));
  }
  if (df.is_indexed()) plan->nearest.emplace(*dst.palette, dst.space, options.match);
  // 8-bit colours to a palette: RGB888 rows (a fast path or the integer
  // rules, exact for 8-bit fields) and NearestColour's 8-bit table. The float
  // plan would hand nearest() those codes over 255, which it answers from
  // the same table, so the indices are the same.
  if (options.fast_paths && df.is_indexed() && !sf.is_indexed() && no_ops && !sf.is_float() &&
      eight_bit_colour(sf)) {
    Result<Pipeline> rgb = make(src, {formats::RGB888, src.space, nullptr}, options);
    if (!rgb) return rgb.error();
    plan->route = Route::IndicesBy8BitCodes;
    plan->to_rgb888 = rgb->plan_;
    plan->path = "indices-by-8-bit-codes";
    return Pipeline(std::move(plan));
  }

  plan->route = Route::Float;
  plan->path = "general/float";
  plan->keep_emissive = options.zero_alpha == ZeroAlpha::KeepEmissive;
  for (OpKind op : plan->ops) {
    if (op == OpKind::Transform) {
      ConversionOptions conversion;
      conversion.adaptation = options.adaptation;
      Result<Transform> t =
          Transform::make(as_colour_space(src.space), as_colour_space(dst.space), conversion);
      if (!t) return t.error();
      plan->transform = std::move(*t);
      // Nothing but the transform between 8-bit RGB pixels: its correctly
      // rounded 8-bit kernel.
      if (options.fast_paths && plan->ops.size() == 1 && !df.is_indexed())
        if (std::optional<detail::Transform8Path> k = detail::find_transform8_path(
                sf, df, *plan->transform, detail::simd_target_for(options.simd))) {
          plan->route = Route::Transform8;
          plan->transform8 = std::move(*k);
          plan->path = plan->transform8.name;
        }
      // And between 16-bit RGB pixels: Transform's correctly rounded 16-bit path.
      if (options.fast_paths && plan->ops.size() == 1)
        if (std::optional<Rgb16Layout> l = rgb16_layout(sf, df)) {
          plan->route = Route::Transform16;
          plan->rgb16 = *l;
          plan->path = "general/transform16";
        }
      if (plan->route == Route::Float) tabulate_decoding(*plan);
    } else if (op == OpKind::Luma) {
      plan->luma_weights = luma_weights(dst.space, options.luma);
      plan->linear_luma = options.luma_domain == Domain::Linear;
    }
  }
  return Pipeline(std::move(plan));
}

std::size_t Pipeline::Plan::float_row(const std::byte* in, std::byte* out, std::size_t w,
                                      Scratch& s) const noexcept {
  s.rgba.resize(4 * w);
  float* const px = s.rgba.data();
  const std::size_t bad = unpack->unpack_float(src.format, src.palette.get(), in, w, px);
  if (bad != detail::kAllIndicesValid) return bad;
  for (OpKind op : ops) switch (op) {
      case OpKind::Unpremultiply:
        for (std::size_t x = 0; x < w; ++x) {
          float* p = px + 4 * x;
          const float a = p[kA];
          for (int i = 0; i < 3; ++i) p[i] = a > 0 ? p[i] / a : keep_emissive ? p[i] : 0.0f;
        }
        break;
      case OpKind::Transform:
        s.rgb_in.resize(3 * w), s.rgb_out.resize(3 * w);
        if (!decoded_codes[0].empty()) {
          // The samples are still codes over their maximum: decoded by table.
          for (std::size_t x = 0; x < w; ++x)
            for (int i = 0; i < 3; ++i)
              s.rgb_in[3 * x + i] =
                  decoded_codes[i]
                               [static_cast<std::uint32_t>(px[4 * x + i] * code_scale[i] + 0.5f)];
          transform->apply_decoded(std::span<const float>(s.rgb_in), std::span<float>(s.rgb_out));
        } else {
          for (std::size_t x = 0; x < w; ++x)
            for (int i = 0; i < 3; ++i) s.rgb_in[3 * x + i] = px[4 * x + i];
          transform->apply(std::span<const float>(s.rgb_in), std::span<float>(s.rgb_out));
        }
        for (std::size_t x = 0; x < w; ++x)
          for (int i = 0; i < 3; ++i) px[4 * x + i] = s.rgb_out[3 * x + i];
        break;
      case OpKind::Luma: {
        const TransferFunction& tf = dst.space.transfer;
        const std::array<double, 3>& k = luma_weights;
        for (std::size_t x = 0; x < w; ++x) {
          float* p = px + 4 * x;
          const double Y = linear_luma
                               ? tf.encode(k[0] * tf.decode(p[kR]) + k[1] * tf.decode(p[kG]) +
                                           k[2] * tf.decode(p[kB]))
                               : k[0] * p[kR] + k[1] * p[kG] + k[2] * p[kB];
          p[kR] = p[kG] = p[kB] = static_cast<float>(Y);
        }
        break;
      }
      case OpKind::Premultiply: {
        // convert.hpp's ZeroAlpha: an emissive pixel's colour passes unscaled.
        const bool emissive = keep_emissive && !ops.empty() && ops.front() == OpKind::Unpremultiply;
        for (std::size_t x = 0; x < w; ++x) {
          float* p = px + 4 * x;
          if (emissive && !(p[kA] > 0)) continue;
          for (int i = 0; i < 3; ++i) p[i] *= p[kA];
        }
        break;
      }
    }
  if (nearest) {
    s.indices.resize(w);
    for (std::size_t x = 0; x < w; ++x) {
      const float* p = px + 4 * x;
      s.indices[x] = nearest->nearest(p[kR], p[kG], p[kB]);
    }
    pack->pack_indices(dst.format, s.indices.data(), w, out);
  } else {
    pack->pack_float(dst.format, px, w, out);
  }
  return detail::kAllIndicesValid;
}

std::size_t Pipeline::Plan::row(const std::byte* in, std::byte* out, std::size_t w,
                                Scratch& s) const noexcept {
  switch (route) {
    case Route::Fast:
      fast.kernel(in, out, w, fast.params);
      return detail::kAllIndicesValid;
    case Route::Indices: {
      s.indices.resize(w);
      unpack->unpack_indices(src.format, in, w, s.indices.data());
      const std::size_t size = src.palette->size();
      for (std::size_t x = 0; x < w; ++x)
        if (s.indices[x] >= size) return x;
      pack->pack_indices(dst.format, s.indices.data(), w, out);
      return detail::kAllIndicesValid;
    }
    case Route::Integer: {
      s.codes.resize(4 * w);
      const std::size_t bad =
          unpack->unpack_integer(src.format, src.palette.get(), in, w, s.codes.data());
      if (bad != detail::kAllIndicesValid) return bad;
      pack->pack_integer(dst.format, integer_bits, s.codes.data(), w, out);
      return detail::kAllIndicesValid;
    }
    case Route::IndicesBy8BitCodes: {
      s.rgb888.resize(3 * w);
      // The RGB888 plan is fast or integer: it uses none of s.rgb888 and s.indices.
      const std::size_t bad = to_rgb888->row(in, s.rgb888.data(), w, s);
      if (bad != detail::kAllIndicesValid) return bad;
      s.indices.resize(w);
      const std::byte* p = s.rgb888.data();
      for (std::size_t x = 0; x < w; ++x, p += 3)
        s.indices[x] =
            nearest->nearest8(static_cast<std::uint8_t>(p[0]), static_cast<std::uint8_t>(p[1]),
                              static_cast<std::uint8_t>(p[2]));
      pack->pack_indices(dst.format, s.indices.data(), w, out);
      return detail::kAllIndicesValid;
    }
    case Route::Transform8:
      transform8.kernel(*transform, in, out, w, transform8.params);
      return detail::kAllIndicesValid;
    case Route::Transform16: {
      s.rgb16_in.resize(3 * w), s.rgb16_out.resize(3 * w);
      const Rgb16Layout& l = rgb16;
      for (std::size_t x = 0; x < w; ++x)
        for (std::size_t c = 0; c < 3; ++c)
          s.rgb16_in[3 * x + c] = sample16(in + l.in_bytes * x + l.source_rgb[c]);
      transform->apply(std::span<const std::uint16_t>(s.rgb16_in),
                       std::span<std::uint16_t>(s.rgb16_out));
      for (std::size_t x = 0; x < w; ++x)
        for (std::size_t j = 0; j < l.samples; ++j) {
          const std::uint8_t f = l.from[j];
          const std::uint16_t v =
              f < 3 ? s.rgb16_out[3 * x + f]
              : f == Rgb16Layout::kOpaque
                  ? std::uint16_t{65535}
                  : sample16(in + l.in_bytes * x + (f - Rgb16Layout::kFromSource));
          std::memcpy(out + l.out_bytes * x + l.offset[j], &v, 2);
        }
      return detail::kAllIndicesValid;
    }
    case Route::Float:
      return float_row(in, out, w, s);
  }
  return detail::kAllIndicesValid;
}

namespace {

Result<bool> check_view(const ConstImageView& v, const ImageDescription& d, const char* which) {
  if (!detail::same_layout(v.format(), d.format))
    return Error{std::string("the ") + which + " image is " + std::string(v.format().name) +
                 ", the plan's " + which + " is " + std::string(d.format.name)};
  if (!same_encoding(v.space(), d.space))
    return Error{std::string("the ") + which + " image is in " + v.space().name + ", the plan's " +
                 which + " in " + d.space.name};
  if (d.format.is_indexed() &&
      (v.palette() == nullptr || d.palette == nullptr || !(*v.palette() == *d.palette)))
    return Error{std::string("the ") + which + " image's palette is not the plan's"};
  return true;
}

// Progress across strips that finish in any order: the callback sees the
// fraction of rows done, rising, from one thread at a time.
class StripProgress {
 public:
  StripProgress(const ProgressCallback& callback, std::size_t rows)
      : callback_(callback), rows_(rows) {}
  void add(std::size_t rows) {
    if (!callback_) return;
    const std::lock_guard lock(mutex_);
    done_ += rows;
    if (done_ < rows_) callback_(static_cast<double>(done_) / static_cast<double>(rows_));
  }
  void finished() const {
    if (callback_) callback_(1.0);
  }

 private:
  const ProgressCallback& callback_;
  std::size_t rows_, done_ = 0;
  std::mutex mutex_;
};

// The first bad index in raster order over strips that run in any order.
class FirstBadIndex {
 public:
  void record(std::size_t x, std::size_t y) {
    const std::lock_guard lock(mutex_);
    if (!found_ || y < y_ || (y == y_ && x < x_)) found_ = true, x_ = x, y_ = y;
  }
  bool found() const noexcept { return found_; }
  std::size_t x() const noexcept { return x_; }
  std::size_t y() const noexcept { return y_; }

 private:
  std::mutex mutex_;
  bool found_ = false;
  std::size_t x_ = 0, y_ = 0;
};

}  // namespace

Result<RunReport> Pipeline::run(const ConstImageView& src, const ImageView& dst,
                                const RunOptions& options) const {
  if (src.width() == 0 || dst.width() == 0)
    return Error{"convert needs two images, and one of them is empty"};
  if (src.width() != dst.width() || src.height() != dst.height())
    return Error{"convert needs images of the same size: the source is " +
                 dims(src.width(), src.height()) + ", the destination " +
                 dims(dst.width(), dst.height())};
  if (overlap_in_memory(src, dst))
    return Error{"the source and destination images overlap in memory"};
  if (Result<bool> ok = check_view(src, plan_->src, "source"); !ok) return ok.error();
  if (Result<bool> ok = check_view(dst, plan_->dst, "destination"); !ok) return ok.error();

  const Plan& plan = *plan_;
  const std::size_t w = src.width(), h = src.height();
  const std::size_t rows_per_strip = detail::strip_rows(w);
  const std::size_t strips = (h + rows_per_strip - 1) / rows_per_strip;
  StripProgress progress(options.progress, h);
  FirstBadIndex first_bad;
  const auto run_rows = [&](std::size_t begin, std::size_t end) {
    Scratch scratch;
    for (std::size_t s = begin; s < end; ++s) {
      const std::size_t y0 = s * rows_per_strip, y1 = std::min(h, y0 + rows_per_strip);
      for (std::size_t y = y0; y < y1; ++y) {
        const std::size_t bad = plan.row(src.row(y), dst.row(y), w, scratch);
        if (bad != detail::kAllIndicesValid) {
          first_bad.record(bad, y);
          return;
        }
      }
      progress.add(y1 - y0);
    }
  };
  detail::run_strips(strips, options.threads, run_rows);
  if (first_bad.found()) {
    // The index as stored, for the message.
    const std::size_t x = first_bad.x(), y = first_bad.y();
    std::vector<std::uint8_t> indices(x + 1);
    plan.unpack->unpack_indices(src.format(), src.row(y), x + 1, indices.data());
    return detail::index_beyond_palette(indices[x], x, options.first_row + y,
                                        plan.src.palette->size());
  }
  progress.finished();
  return RunReport{plan.path};
}

const ImageDescription& Pipeline::source() const noexcept {
  return plan_->src;
}
const ImageDescription& Pipeline::destination() const noexcept {
  return plan_->dst;
}
std::string_view Pipeline::path() const noexcept {
  return plan_->path;
}

std::vector<std::string> Pipeline::ops() const {
  const Plan& p = *plan_;
  std::vector<std::string> out;
  out.push_back("unpack:" + std::string(p.src.format.name));
  switch (p.route) {
    case Route::Fast:
      out.push_back("kernel:" + p.fast.name);
      break;
    case Route::Indices:
      out.emplace_back("indices");
      break;
    case Route::Integer:
      out.emplace_back("rescale-codes");
      break;
    case Route::IndicesBy8BitCodes:
      out.emplace_back("to-rgb888");
      out.emplace_back("nearest8");
      break;
    case Route::Transform8:
      out.push_back("kernel:" + p.transform8.name);
      break;
    case Route::Transform16:
      out.emplace_back("transform16");
      break;
    case Route::Float:
      for (OpKind op : p.ops) {
        if (op == OpKind::Transform && !p.decoded_codes[0].empty())
          out.emplace_back("decode-codes-by-table");
        out.emplace_back(op_name(op));
      }
      if (p.nearest) out.emplace_back("nearest");
      break;
  }
  out.push_back("pack:" + std::string(p.dst.format.name));
  return out;
}

}  // namespace colourconv::fb
