#include "colourconv/fb/dither.hpp"

#include "colourconv/fb/io/image_stream.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <tuple>

#include "colourconv/fb/sample_rules.hpp"
#include "colourconv/name_table.hpp"
#include "detail/dither_engines.hpp"

namespace colourconv::fb {

namespace {

using detail::LevelSet;

// The engines index a row's values with int (x · channels + c).
constexpr std::size_t kMaxDitherWidth = std::size_t{1} << 28;

constexpr DitherFamily kOrdered = DitherFamily::Ordered, kDiffusion = DitherFamily::ErrorDiffusion;
constexpr std::uint8_t bit(DitherSetting s) {
  return static_cast<std::uint8_t>(1u << static_cast<unsigned>(s));
}
// What each family and method reads beyond the method itself.
// Every ordered method reads the palette spread; those of a mask (not the
// constant threshold, not the screen) take the caller's mask instead.
constexpr std::uint8_t kSpread = bit(DitherSetting::PaletteSpread),
                       kMask = bit(DitherSetting::Mask) | kSpread, kNone = kSpread,
                       kHalftone = bit(DitherSetting::HalftoneSize) | kMask,
                       kScreen = bit(DitherSetting::Screen) | kSpread,
                       kBlueNoise = bit(DitherSetting::BlueNoise) | kMask,
                       kDiffusionSettings =
                           bit(DitherSetting::Serpentine) | bit(DitherSetting::Amount);

// clang-format off
constexpr DitherMethodInfo kMethods[] = {
    {DitherMethod::Threshold, "threshold", kOrdered, "a fixed threshold of one half: each value to its nearest level", kNone},
    {DitherMethod::Bayer2, "bayer2", kOrdered, "ordered dither, 2x2 Bayer matrix (5 levels between two outputs)", kMask},
    {DitherMethod::Bayer4, "bayer4", kOrdered, "ordered dither, 4x4 Bayer matrix (17 levels)", kMask},
    {DitherMethod::Bayer8, "bayer8", kOrdered, "ordered dither, 8x8 Bayer matrix (65 levels)", kMask},
    {DitherMethod::Bayer16, "bayer16", kOrdered, "ordered dither, 16x16 Bayer matrix (257 levels)", kMask},
    {DitherMethod::BlueNoise, "blue-noise", kOrdered, "ordered dither with a void-and-cluster blue-noise mask (64x64, seeded)", kBlueNoise},
    {DitherMethod::Halftone, "halftone", kOrdered, "the course text's n x n halftone patterns, n^2 + 1 levels (--halftone N)", kHalftone},
    {DitherMethod::Screen, "screen", kOrdered, "a clustered-dot screen at an angle and frequency (--screen ANGLE,LPI --dpi D)", kScreen},
    {DitherMethod::FloydSteinberg, "floyd-steinberg", kDiffusion, "error diffusion, Floyd-Steinberg (1976): 4 neighbours, /16", kDiffusionSettings},
    {DitherMethod::JarvisJudiceNinke, "jarvis-judice-ninke", kDiffusion, "error diffusion, Jarvis, Judice and Ninke (1976): 12 neighbours, /48", kDiffusionSettings},
    {DitherMethod::Stucki, "stucki", kDiffusion, "error diffusion, Stucki (1981): 12 neighbours, /42", kDiffusionSettings},
    {DitherMethod::Atkinson, "atkinson", kDiffusion, "error diffusion, Atkinson (Apple): 6 neighbours, 1/8 each, 3/4 of the error", kDiffusionSettings},
    {DitherMethod::Burkes, "burkes", kDiffusion, "error diffusion, Burkes (1988): 7 neighbours over two rows, /32", kDiffusionSettings},
    {DitherMethod::Sierra, "sierra", kDiffusion, "error diffusion, Sierra (1989): 10 neighbours over three rows, /32", kDiffusionSettings},
    {DitherMethod::SierraTwoRow, "sierra-two-row", kDiffusion, "error diffusion, two-row Sierra (1990): 7 neighbours, /16", kDiffusionSettings},
    {DitherMethod::SierraLite, "sierra-lite", kDiffusion, "error diffusion, Sierra Lite (1990): 3 neighbours, /4", kDiffusionSettings},
};
// clang-format on

constexpr bool methods_in_order() {
  for (std::size_t i = 0; i < std::size(kMethods); ++i)
    if (static_cast<std::size_t>(kMethods[i].method) != i) return false;
  return true;
}
static_assert(methods_in_order());

constexpr std::size_t kFirstDiffusion = static_cast<std::size_t>(DitherMethod::FloydSteinberg);
static_assert(std::size(kMethods) - kFirstDiffusion == kDiffusionKernels.size());

// The diffusion methods and the kernels are the same list in the same
// order, under the same names.
constexpr bool kernels_match_methods() {
  for (std::size_t i = 0; i < kDiffusionKernels.size(); ++i)
    if (kDiffusionKernels[i].name != kMethods[kFirstDiffusion + i].name) return false;
  return true;
}
static_assert(kernels_match_methods());

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

bool source_has_alpha(const ConstImageView& image) {
  const PixelFormat& f = image.format();
  return f.has_alpha() || (f.is_indexed() && image.palette() && image.palette()->has_alpha());
}

// --- the shape of the output ------------------------------------------------------------

struct Shape {
  PixelFormat format;
  int channels = 1;
};

Result<Shape> shape_of(const PixelFormat& source, bool has_alpha, const DitherTarget& target) {
  const auto check_levels = [](int n) -> Result<bool> {
    if (n < 2 || n > 256)
      return Error{"dithering needs 2 to 256 levels per channel, not " + std::to_string(n)};
    return true;
  };
  switch (target.kind) {
    case DitherTarget::Kind::Grey: {
      Result<bool> ok = check_levels(target.levels);
      if (!ok) return ok.error();
      if (target.levels == 2) return Shape{formats::GREY1, 1};
      return Shape{has_alpha ? formats::GREYA88 : formats::GREY8, 1};
    }
    case DitherTarget::Kind::Levels: {
      Result<bool> ok = check_levels(target.levels);
      if (!ok) return ok.error();
      if (source.is_grey()) return Shape{has_alpha ? formats::GREYA88 : formats::GREY8, 1};
      return Shape{has_alpha ? formats::RGBA8888 : formats::RGB888, 3};
    }
    case DitherTarget::Kind::CodeLevels: {
      static constexpr const char* kNames[3] = {"red", "green", "blue"};
      for (std::size_t c = 0; c < 3; ++c) {
        const std::vector<std::uint8_t>& codes = target.codes[c];
        if (codes.size() < 2)
          return Error{std::string("the ") + kNames[c] +
                       " channel needs at least 2 code levels, not " +
                       std::to_string(codes.size())};
        for (std::size_t i = 1; i < codes.size(); ++i)
          if (codes[i] <= codes[i - 1])
            return Error{std::string("the ") + kNames[c] +
                         " channel's code levels must be strictly ascending: " +
                         std::to_string(codes[i]) + " follows " + std::to_string(codes[i - 1])};
      }
      return Shape{has_alpha ? formats::RGBA8888 : formats::RGB888, 3};
    }
    case DitherTarget::Kind::Format: {
      const PixelFormat& f = target.format;
      const std::string name(f.name);
      if (f.is_indexed())
        return Error{"to dither to " + name + ", give a palette (DitherTarget::to_palette)"};
      if (f.is_float()) return Error{name + " holds floats: there is nothing to dither to"};
      if (f.alpha == AlphaKind::Premultiplied)
        return Error{"dithering writes straight alpha, not " + name +
                     ": dither to the straight form and convert() it"};
      if (!f.is_grey() && !f.is_rgb()) return Error{name + " has no colour channels to dither"};
      return Shape{f, f.is_grey() ? 1 : 3};
    }
    case DitherTarget::Kind::Palette:
      if (target.palette.empty()) return Error{"dithering to a palette needs at least one colour"};
      return Shape{formats::INDEXED8, 3};
  }
  return Error{"unknown dither target"};
}

// --- the levels ---------------------------------------------------------------------------

// Levels at 8-bit codes, written as those codes in a field of `bits` (8, or
// 1 for GREY1, where the codes are 0 and 255).
LevelSet from_codes8(const std::vector<std::uint32_t>& codes, const TransferFunction& tf,
                     Domain domain, int bits = 8) {
  std::vector<float> values;
  std::vector<std::uint32_t> written;
  for (std::uint32_t c : codes) {
    values.push_back(detail::to_domain(code_to_float(c, 8), tf, domain));
    written.push_back(rescale_code(c, 8, bits));
  }
  return LevelSet(std::move(values), std::move(written));
}

// n levels evenly spaced in encoded values, as 8-bit codes: round(k·255/(n−1)),
// halves up (n = 3: 0, 128, 255).
std::vector<std::uint32_t> even_codes(int n) {
  std::vector<std::uint32_t> codes;
  const auto d = static_cast<std::uint32_t>(n - 1);
  for (std::uint32_t k = 0; k <= d; ++k) codes.push_back((2 * k * 255 + d) / (2 * d));
  return codes;
}

// A format field's levels: its codes k as convert() widens them to 8 bits
// (bit replication), for fields of up to 8 bits; wider fields at their exact
// values k/(2^b − 1) (dither.hpp).
LevelSet format_levels(int b, const TransferFunction& tf, Domain domain) {
  std::vector<float> values;
  std::vector<std::uint32_t> codes;
  const std::uint32_t top = max_code(b);
  for (std::uint32_t k = 0; k <= top; ++k) {
    const float encoded = b <= 8 ? code_to_float(rescale_code(k, b, 8), 8) : code_to_float(k, b);
    values.push_back(detail::to_domain(encoded, tf, domain));
    codes.push_back(k);
  }
  return LevelSet(std::move(values), std::move(codes));
}

// libimagequant's internal gamma (pam.h, `internal_gamma = 0.5499`): its
// colours are linear light to this power.
constexpr double kInternalGamma = 0.5499;

// GammaRGB's and LinearRGB's coordinates: linear light (relative to the code
// 255's, for transfer functions whose top is not 1) to the power `exponent`,
// scaled to the integers of detail::kMaxCoordinate; kept non-decreasing.
detail::CodeCoordinates power_coordinates(const TransferFunction& tf, double exponent) {
  detail::CodeCoordinates c{};
  const double decoded_top = tf.decode(1.0), top = decoded_top > 0 ? decoded_top : 1.0;
  std::int32_t previous = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double linear = std::clamp(tf.decode(static_cast<double>(i) / 255.0) / top, 0.0, 1.0);
    const auto v =
        static_cast<std::int32_t>(std::lround(detail::kMaxCoordinate * std::pow(linear, exponent)));
    c[i] = previous = std::max(previous, v);
  }
  return c;
}

detail::PaletteLevels palette_levels(const Palette& palette, const RgbSpace& space,
                                     PaletteMatch match, Domain domain) {
  detail::PaletteLevels p;
  if (match == PaletteMatch::EncodedRGB)
    p.rgb.emplace(palette, detail::code_value_coordinates());
  else if (match == PaletteMatch::GammaRGB)
    p.rgb.emplace(palette, power_coordinates(space.transfer, kInternalGamma));
  else if (match == PaletteMatch::LinearRGB)
    p.rgb.emplace(palette, power_coordinates(space.transfer, 1.0));
  else
    p.perceptual.emplace(palette, space,
                         match == PaletteMatch::OKLab ? MatchSpace::OKLab : MatchSpace::CIELAB);
  const TransferFunction& tf = space.transfer;
  std::vector<float> values, midpoints;
  std::vector<std::uint32_t> codes;
  for (std::uint32_t c = 0; c < 256; ++c) {
    values.push_back(detail::to_domain(code_to_float(c, 8), tf, domain));
    codes.push_back(c);
    if (c < 255)
      midpoints.push_back(detail::to_domain((static_cast<float>(c) + 0.5f) / 255.0f, tf, domain));
  }
  p.code8 = LevelSet(std::move(values), std::move(codes), std::move(midpoints));
  p.low = {1, 1, 1}, p.high = {0, 0, 0};
  for (const Rgba8& e : palette.entries()) {
    const std::array<float, 3> v = {detail::to_domain(code_to_float(e.r, 8), tf, domain),
                                    detail::to_domain(code_to_float(e.g, 8), tf, domain),
                                    detail::to_domain(code_to_float(e.b, 8), tf, domain)};
    for (std::size_t c = 0; c < 3; ++c)
      p.low[c] = std::min(p.low[c], v[c]), p.high[c] = std::max(p.high[c], v[c]);
    p.entries.push_back(v);
  }
  const float top = detail::to_domain(1.0f, tf, domain);
  for (std::size_t c = 0; c < 3; ++c) {
    p.carry_low[c] = p.low[c] <= 0 ? -0.5f : p.low[c];
    p.carry_high[c] = p.high[c] >= top ? 1.5f : p.high[c];
  }
  return p;
}

// The palette's typical step: the median, over the entries, of the largest
// channel difference to the nearest other (distinct) entry.
float default_spread(const std::vector<std::array<float, 3>>& entries) {
  std::vector<float> nearest;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t j = 0; j < entries.size(); ++j) {
      float d = 0;
      for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::fabs(entries[i][c] - entries[j][c]));
      if (d > 0) best = std::min(best, d);
    }
    if (std::isfinite(best)) nearest.push_back(best);
  }
  if (nearest.empty()) return 0;
  std::sort(nearest.begin(), nearest.end());
  const std::size_t n = nearest.size();
  return n % 2 ? nearest[n / 2] : (nearest[n / 2 - 1] + nearest[n / 2]) * 0.5f;
}

Result<detail::ThresholdRows> thresholds_for(const DitherOptions& o) {
  const auto from = [](Result<ThresholdMask> m) -> Result<detail::ThresholdRows> {
    if (!m) return m.error();
    return detail::ThresholdRows(*m);
  };
  if (o.method == DitherMethod::Threshold) return detail::ThresholdRows(0.5f);
  if (o.method == DitherMethod::Screen) {
    Result<ClusteredDotScreen> s = ClusteredDotScreen::make(o.screen);
    if (!s) return s.error();
    return detail::ThresholdRows(std::move(*s));
  }
  if (o.mask) {
    const ThresholdMask& m = *o.mask;
    if (m.width < 1 || m.height < 1 ||
        m.rank.size() != static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height))
      return Error{"the threshold mask given is empty or its ranks do not fill its " +
                   std::to_string(m.width) + "x" + std::to_string(m.height) + " cells"};
    return detail::ThresholdRows(m);
  }
  switch (o.method) {
    case DitherMethod::Bayer2:
      return from(bayer_matrix(2));
    case DitherMethod::Bayer4:
      return from(bayer_matrix(4));
    case DitherMethod::Bayer8:
      return from(bayer_matrix(8));
    case DitherMethod::Bayer16:
      return from(bayer_matrix(16));
    case DitherMethod::BlueNoise:
      return from(blue_noise_mask(o.blue_noise_size, o.blue_noise_seed));
    case DitherMethod::Halftone:
      return from(halftone_pattern(o.halftone_size));
    default:
      break;
  }
  return Error{"not an ordered dither method"};
}

}  // namespace

// --- names ----------------------------------------------------------------------------------

std::span<const DitherMethodInfo> dither_methods() noexcept {
  return kMethods;
}

const DitherMethodInfo& dither_method_info(DitherMethod method) noexcept {
  const auto i = static_cast<std::size_t>(method);
  return kMethods[i < std::size(kMethods) ? i : 0];
}

// The names of kMethods, in its order.
constexpr auto kMethodNames = [] {
  std::array<NameEntry<DitherMethod>, std::size(kMethods)> entries{};
  for (std::size_t i = 0; i < entries.size(); ++i)
    entries[i] = {kMethods[i].name, kMethods[i].method};
  return NameTable<DitherMethod, std::size(kMethods)>("dither method", entries);
}();

Result<DitherMethod> dither_method_by_name(std::string_view name) {
  return kMethodNames.parse(name);
}

bool dither_method_reads(DitherMethod method, DitherSetting setting) noexcept {
  return (dither_method_info(method).settings & bit(setting)) != 0;
}

std::vector<std::string_view> dither_methods_reading(DitherSetting setting) {
  std::vector<std::string_view> names;
  for (const DitherMethodInfo& m : kMethods)
    if (m.settings & bit(setting)) names.push_back(m.name);
  return names;
}

std::optional<DiffusionKernelId> diffusion_kernel_of(DitherMethod method) noexcept {
  const auto i = static_cast<std::size_t>(method);
  if (i < kFirstDiffusion || i >= std::size(kMethods)) return std::nullopt;
  return static_cast<DiffusionKernelId>(i - kFirstDiffusion);
}

constexpr NameTable<PaletteMatch, 6> kPaletteMatches{"palette match",
                                                     {{{"gamma-rgb", PaletteMatch::GammaRGB},
                                                       {"linear-rgb", PaletteMatch::LinearRGB},
                                                       {"rgb", PaletteMatch::EncodedRGB},
                                                       {"oklab", PaletteMatch::OKLab},
                                                       {"lab", PaletteMatch::CIELAB},
                                                       {"cielab", PaletteMatch::CIELAB, true}}}};

Result<PaletteMatch> palette_match_by_name(std::string_view name) {
  return kPaletteMatches.parse(name);
}

std::string_view palette_match_name(PaletteMatch match) noexcept {
  return kPaletteMatches.name(match);
}

PaletteMatch dither_palette_match(const DitherTarget& target,
                                  const DitherOptions& options) noexcept {
  if (target.match) return *target.match;
  if (dither_domain(options) == Domain::Encoded) return PaletteMatch::EncodedRGB;
  return diffusion_kernel_of(options.method) ? PaletteMatch::GammaRGB : PaletteMatch::LinearRGB;
}

Domain dither_domain(const DitherOptions& options) noexcept {
  if (options.domain) return *options.domain;
  return diffusion_kernel_of(options.method) ? Domain::Linear : Domain::Encoded;
}

// --- targets --------------------------------------------------------------------------------

DitherTarget DitherTarget::grey(int levels) {
  DitherTarget t;
  t.kind = Kind::Grey, t.levels = levels;
  return t;
}
DitherTarget DitherTarget::per_channel(int levels) {
  DitherTarget t;
  t.kind = Kind::Levels, t.levels = levels;
  return t;
}
DitherTarget DitherTarget::code_levels(std::array<std::vector<std::uint8_t>, 3> codes) {
  DitherTarget t;
  t.kind = Kind::CodeLevels, t.codes = std::move(codes);
  return t;
}
DitherTarget DitherTarget::pixel_format(const PixelFormat& format) {
  DitherTarget t;
  t.kind = Kind::Format, t.format = format;
  return t;
}
DitherTarget DitherTarget::to_palette(Palette palette) {
  DitherTarget t;
  t.kind = Kind::Palette, t.palette = std::move(palette);
  return t;
}
DitherTarget DitherTarget::to_palette(Palette palette, PaletteMatch match) {
  DitherTarget t;
  t.kind = Kind::Palette, t.palette = std::move(palette), t.match = match;
  return t;
}

DitherTarget DitherTarget::to_palette(Palette palette, MatchSpace match) {
  return to_palette(std::move(palette),
                    match == MatchSpace::OKLab ? PaletteMatch::OKLab : PaletteMatch::CIELAB);
}

Result<PixelFormat> dither_output_format(const PixelFormat& source, bool source_has_alpha,
                                         const DitherTarget& target) {
  Result<Shape> s = shape_of(source, source_has_alpha, target);
  if (!s) return s.error();
  return s->format;
}

// --- the front door -------------------------------------------------------------------------

namespace {

// Everything dither() decides before the first row: validated options, the
// output's shape, the levels or palette, the engine.
struct PreparedDither {
  Shape shape;
  Domain domain = Domain::Linear;
  std::optional<DiffusionKernelId> kernel;
  std::optional<detail::ThresholdRows> thresholds;
  detail::EnginePlan plan;
  bool has_alpha = false;
};

// `image` gives the format, space and palette (its rows are not read).
// Options the method does not read, set away from their defaults, are
// refused rather than ignored: a caller who sets them has a mistake to hear
// of. (An option set to its default changes nothing, read or not.)
Result<bool> check_settings_read(const DitherOptions& o) {
  const DitherOptions d;
  const bool screen = o.screen.angle_degrees != d.screen.angle_degrees ||
                      o.screen.lines_per_inch != d.screen.lines_per_inch ||
                      o.screen.dots_per_inch != d.screen.dots_per_inch;
  const std::tuple<bool, DitherSetting, std::string_view> settings[] = {
      {o.serpentine != d.serpentine, DitherSetting::Serpentine, "serpentine"},
      {o.amount != d.amount, DitherSetting::Amount, "amount"},
      {o.halftone_size != d.halftone_size, DitherSetting::HalftoneSize, "halftone_size"},
      {screen, DitherSetting::Screen, "screen"},
      {o.blue_noise_size != d.blue_noise_size || o.blue_noise_seed != d.blue_noise_seed,
       DitherSetting::BlueNoise, "blue_noise_size and blue_noise_seed"},
      {o.mask != nullptr, DitherSetting::Mask, "mask"},
      {o.palette_spread.has_value(), DitherSetting::PaletteSpread, "palette_spread"}};
  for (const auto& [set, setting, name] : settings) {
    if (!set || dither_method_reads(o.method, setting)) continue;
    return Error{"the dither option " + std::string(name) + " is read by " +
                 alternatives(dither_methods_reading(setting)) + ", not by " +
                 std::string(dither_method_info(o.method).name)};
  }
  return true;
}

Result<PreparedDither> prepare_dither(const ConstImageView& image, const DitherTarget& target,
                                      const DitherOptions& options) {
  if (static_cast<std::size_t>(options.method) >= std::size(kMethods))
    return Error{"unknown dither method (" + std::to_string(static_cast<int>(options.method)) +
                 ")"};
  if (Result<bool> read = check_settings_read(options); !read) return read.error();
  if (!(options.amount >= 0 && options.amount <= 1))
    return Error{"the diffusion amount must be from 0 to 1 (0-100 %), not " +
                 number(options.amount)};
  if (options.palette_spread &&
      !(*options.palette_spread >= 0 && std::isfinite(*options.palette_spread)))
    return Error{"the palette spread must be a finite number of at least 0, not " +
                 number(*options.palette_spread)};
  if (image.width() == 0 || image.height() == 0) return Error{"dithering needs a non-empty image"};
  if (image.width() > kMaxDitherWidth)
    return Error{"dithering takes rows of up to " + std::to_string(kMaxDitherWidth) +
                 " pixels, not " + std::to_string(image.width())};
  if (image.format().is_indexed() && (image.palette() == nullptr || image.palette()->empty()))
    return Error{"the " + std::string(image.format().name) + " image to dither has no palette"};

  PreparedDither p;
  p.has_alpha = source_has_alpha(image);
  Result<Shape> shape = shape_of(image.format(), p.has_alpha, target);
  if (!shape) return shape.error();
  p.shape = *shape;
  p.domain = dither_domain(options);
  p.kernel = diffusion_kernel_of(options.method);

  // Validate the ordered method's parameters before any work.
  if (!p.kernel) {
    Result<detail::ThresholdRows> t = thresholds_for(options);
    if (!t) return t.error();
    p.thresholds.emplace(std::move(*t));
  }

  const RgbSpace& space = image.space();
  const TransferFunction& tf = space.transfer;
  detail::EnginePlan& plan = p.plan;
  plan.channels = p.shape.channels;
  switch (target.kind) {
    case DitherTarget::Kind::Grey:
    case DitherTarget::Kind::Levels:
      // 8-bit codes, or GREY1's 0 and 1 for two grey levels.
      for (int c = 0; c < plan.channels; ++c)
        plan.levels[static_cast<std::size_t>(c)] = from_codes8(
            even_codes(target.levels), tf, p.domain, p.shape.format == formats::GREY1 ? 1 : 8);
      break;
    case DitherTarget::Kind::CodeLevels:
      for (std::size_t c = 0; c < 3; ++c)
        plan.levels[c] =
            from_codes8({target.codes[c].begin(), target.codes[c].end()}, tf, p.domain);
      break;
    case DitherTarget::Kind::Format: {
      const PixelFormat& f = target.format;
      const Channel ch[3] = {f.is_grey() ? Channel::Grey : Channel::R, Channel::G, Channel::B};
      for (int c = 0; c < plan.channels; ++c)
        plan.levels[static_cast<std::size_t>(c)] =
            format_levels(f.field(ch[c])->bits, tf, p.domain);
      break;
    }
    case DitherTarget::Kind::Palette:
      plan.palette.emplace(
          palette_levels(target.palette, space, dither_palette_match(target, options), p.domain));
      break;
  }
  return p;
}

Result<bool> run_engine(const PreparedDither& p, detail::RowSource& source, detail::RowSink& sink,
                        const DitherOptions& options) {
  if (p.kernel)
    return detail::run_error_diffusion(source, sink, p.plan, *p.kernel, options.serpentine,
                                       static_cast<float>(options.amount), options.threads);
  const float spread = p.plan.palette ? static_cast<float>(options.palette_spread.value_or(
                                            default_spread(p.plan.palette->entries)))
                                      : 0.0f;
  const detail::SimdTarget target = detail::simd_target_for(options.simd);
  return detail::run_ordered(source, sink, p.plan, *p.thresholds, spread, options.threads,
                             options.fast_paths ? &target : nullptr);
}

}  // namespace

Result<Image> dither(ConstImageView image, const DitherTarget& target,
                     const DitherOptions& options) {
  Result<PreparedDither> p = prepare_dither(image, target, options);
  if (!p) return p.error();
  Result<detail::RowSource> source = detail::RowSource::make(image, p->shape.channels, p->domain,
                                                             options.luma, options.luma_domain);
  if (!source) return source.error();
  Result<Image> out = Image::make(image.width(), image.height(), p->shape.format);
  if (!out) return out.error();
  out->set_space(image.space());
  if (p->plan.palette) out->set_palette(target.palette);
  detail::RowSink sink(out->view(), {&p->plan.levels[0], &p->plan.levels[1], &p->plan.levels[2]},
                       p->plan.channels, p->has_alpha);
  if (Result<bool> ran = run_engine(*p, *source, sink, options); !ran) return ran.error();
  return out;
}

Result<WriteReport> dither_stream(ImageReader& in, const DitherTarget& target,
                                  const DitherOptions& options, ImageWriter& out,
                                  const ProgressCallback& progress) {
  const std::size_t w = in.width(), h = in.height();
  if (out.width() != w || out.height() != h)
    return Error{"dither_stream needs a writer of the reader's size"};
  // A strip of the source is read when the engine first asks for one of its rows.
  const ImageDescription& from = in.description();
  const std::size_t strip = std::min<std::size_t>(h, std::max<std::size_t>(16, (1u << 18) / w));
  Result<Image> in_strip = Image::make(w, strip, from.format);
  if (!in_strip) return in_strip.error();
  in_strip->set_space(from.space);
  if (from.palette) in_strip->set_palette(*from.palette);
  const ConstImageView in_view = std::as_const(*in_strip).view();
  Result<PreparedDither> p = prepare_dither(in_view, target, options);
  if (!p) return p.error();

  // The dithered rows, gathered by strips and converted to what the file stores.
  const ImageDescription dithered{
      p->shape.format, from.space,
      p->plan.palette ? std::make_shared<const Palette>(target.palette) : nullptr};
  Result<Pipeline> plan = Pipeline::make(dithered, out.stored(), {});
  if (!plan) return plan.error();
  Result<Image> row = Image::make(w, 1, dithered.format),
                done_strip = Image::make(w, strip, dithered.format),
                stored_strip = Image::make(w, strip, out.stored().format);
  if (!row) return row.error();
  if (!done_strip) return done_strip.error();
  if (!stored_strip) return stored_strip.error();
  for (Image* i : {&*row, &*done_strip}) {
    i->set_space(dithered.space);
    if (dithered.palette) i->set_palette(*dithered.palette);
  }
  stored_strip->set_space(out.stored().space);
  if (out.stored().palette) stored_strip->set_palette(*out.stored().palette);

  std::optional<Error> failure;
  std::size_t strip_begin = 0, read_end = 0, gathered_from = 0, gathered = 0;
  const auto flush = [&]() -> Result<bool> {
    if (gathered == 0) return true;
    Result<ConstImageView> a = std::as_const(*done_strip).view().crop(0, 0, w, gathered);
    Result<ImageView> b = stored_strip->view().crop(0, 0, w, gathered);
    if (!a) return a.error();
    if (!b) return b.error();
    if (Result<RunReport> ok = plan->run(*a, *b, {1, nullptr, gathered_from}); !ok)
      return ok.error();
    if (Result<bool> ok = out.write_rows(*b); !ok) return ok.error();
    gathered_from += gathered, gathered = 0;
    if (progress && gathered_from < h)
      progress(static_cast<double>(gathered_from) / static_cast<double>(h));
    return true;
  };

  Result<detail::RowSource> source = detail::RowSource::make(in_view, p->shape.channels, p->domain,
                                                             options.luma, options.luma_domain);
  if (!source) return source.error();
  source->stream_rows(h, [&](std::size_t y) -> Result<const std::byte*> {
    if (failure) return *failure;
    if (y >= read_end) {
      const std::size_t n = std::min(strip, h - read_end);
      Result<ImageView> rows = in_strip->view().crop(0, 0, w, n);
      if (!rows) return rows.error();
      if (Result<bool> ok = in.read_rows(*rows); !ok) return ok.error();
      strip_begin = read_end, read_end += n;
    }
    return in_view.row(y - strip_begin);
  });
  detail::RowSink sink(row->view(), {&p->plan.levels[0], &p->plan.levels[1], &p->plan.levels[2]},
                       p->plan.channels, p->has_alpha);
  const std::size_t row_bytes = row->layout().row_bytes();
  sink.stream_rows([&](std::size_t, const std::byte* bytes) {
    if (failure) return;
    std::memcpy(done_strip->view().row(gathered++), bytes, row_bytes);
    if (gathered == strip)
      if (Result<bool> ok = flush(); !ok) failure = ok.error();
  });
  // Rows are asked for, and handed on, in order, on the calling thread:
  // what runs alongside is the file's own work (the PNG encoder compresses
  // on the workers). A wavefront that took the streamed rows in turn was
  // slower, the reading and writing of a strip holding up every worker: on
  // two cores a 2048² Floyd–Steinberg to 16 colours, PNG to PNG, took 0.38 s
  // with it against 0.31 s without.
  DitherOptions in_order = options;
  in_order.threads = 1;
  if (Result<bool> ran = run_engine(*p, *source, sink, in_order); !ran) return ran.error();
  if (failure) return *failure;
  if (Result<bool> ok = flush(); !ok) return ok.error();
  Result<WriteReport> report = out.finish();
  if (!report) return report.error();
  if (progress) progress(1.0);
  report->converted = !(dithered.format == out.stored().format);
  return report;
}

// --- CMYK separations -------------------------------------------------------------------

Result<CMYKPlanes> screen_CMYK(ConstImageView image, const CMYKScreenOptions& options) {
  if (image.width() == 0 || image.height() == 0) return Error{"screening needs a non-empty image"};
  if (image.width() > kMaxDitherWidth)
    return Error{"screening takes rows of up to " + std::to_string(kMaxDitherWidth) +
                 " pixels, not " + std::to_string(image.width())};
  Result<CMYKOptions> separation = check_CMYK_options(options.separation);
  if (!separation) return separation.error();
  const PixelFormat& pf = options.plane_format;
  if (!(pf == formats::GREY1) && !(pf == formats::GREY8))
    return Error{"CMYK planes are GREY1 or GREY8, not " + std::string(pf.name)};
  std::array<std::optional<detail::ThresholdRows>, 4> screens;
  static constexpr const char* kInks[4] = {"cyan", "magenta", "yellow", "black"};
  for (std::size_t p = 0; p < 4; ++p) {
    ScreenSpec spec;
    spec.angle_degrees = options.angles_degrees[p];
    spec.lines_per_inch = options.lines_per_inch;
    spec.dots_per_inch = options.dots_per_inch;
    Result<ClusteredDotScreen> s = ClusteredDotScreen::make(spec);
    if (!s) return Error{std::string("the ") + kInks[p] + " screen: " + s.error().message};
    screens[p].emplace(std::move(*s));
  }
  Result<detail::RowSource> source =
      detail::RowSource::make(image, 3, Domain::Encoded, LumaWeights::Space, Domain::Linear);
  if (!source) return source.error();

  // Level 0 paper (full scale), level 1 ink (0): the plate as it prints.
  const std::uint32_t paper = max_code(pf.field(Channel::Grey)->bits);
  const LevelSet plate({0.0f, 1.0f}, {paper, 0});
  CMYKPlanes out;
  std::array<std::optional<detail::RowSink>, 4> sinks;
  for (std::size_t p = 0; p < 4; ++p) {
    Result<Image> plane = Image::make(image.width(), image.height(), pf);
    if (!plane) return plane.error();
    out.planes[p] = std::move(*plane);
    sinks[p].emplace(out.planes[p].view(), std::array<const LevelSet*, 3>{&plate, &plate, &plate},
                     1, false);
  }
  const std::size_t w = image.width();
  std::vector<float> rgb(3 * w), t(w);
  std::array<std::vector<float>, 4> coverage;
  for (auto& c : coverage) c.resize(w);
  std::vector<std::uint16_t> ink(w);
  for (std::size_t y = 0; y < image.height(); ++y) {
    Result<bool> ok = source->read_encoded_rgb(y, rgb.data());
    if (!ok) return ok.error();
    // A run of one colour (flat areas, graphics) is separated once.
    std::array<float, 3> last{-1.0f, -1.0f, -1.0f};
    CMYK c;
    for (std::size_t x = 0; x < w; ++x) {
      const std::array<float, 3> here{rgb[3 * x], rgb[3 * x + 1], rgb[3 * x + 2]};
      if (here != last) {
        c = CMY_to_CMYK(RGB_to_CMY({here[0], here[1], here[2]}), *separation).value;
        last = here;
      }
      coverage[0][x] = static_cast<float>(c.C), coverage[1][x] = static_cast<float>(c.M);
      coverage[2][x] = static_cast<float>(c.Y), coverage[3][x] = static_cast<float>(c.K);
    }
    for (std::size_t p = 0; p < 4; ++p) {
      screens[p]->fill(y, t.data(), w);
      for (std::size_t x = 0; x < w; ++x) ink[x] = coverage[p][x] > t[x] ? 1 : 0;
      sinks[p]->write_levels(y, ink.data(), nullptr);
    }
  }
  return out;
}

}  // namespace colourconv::fb
