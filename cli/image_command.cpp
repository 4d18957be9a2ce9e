// colourconv image IN OUT: read a frame buffer (an image file or a raw dump),
// convert its colour space and pixel format, quantise it or map it to a
// palette, cycle its palette, and write it (a file, a raw dump, numbered
// frames or an animated GIF).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "arguments.hpp"
#include "colourconv/fb/builtin_palettes.hpp"
#include "colourconv/fb/colour_cycling.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/dither.hpp"
#include "colourconv/fb/dither_quality.hpp"
#include "colourconv/fb/io/gif_animation.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "colourconv/fb/io/image_stream.hpp"
#include "colourconv/fb/io/raw.hpp"
#include "colourconv/fb/palette_files.hpp"
#include "colourconv/fb/quantise.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/name_table.hpp"
#include "command.hpp"
#include "message.hpp"

namespace colourconv::cli {
namespace {

namespace fs = std::filesystem;
using namespace colourconv::fb;

struct Options {
  std::string in, out;
  std::string to;      // RGB space
  std::string format;  // output pixel format (and raw input's, without --in-format)
  std::size_t stride = 0;
  bool raw = false;
  std::size_t width = 0, height = 0;
  std::string in_format, scan = "linear", in_scan;
  std::size_t in_stride = 0;
  unsigned threads = 0;  // 0: every core
  std::uint64_t max_pixels = ReadLimits::kDefaultMaxPixels;
  std::string in_palette;
  std::string palette, palette_method = "kmeans", match, save_palette;  // match "": the default
  std::vector<std::string> cycles;
  std::int64_t frames = 0;
  int delay = 10;
  bool describe = false;
  bool in_place = false;  // OUT may be IN
  bool keep_emissive = false;
  std::string luma = "space";
  bool luma_encoded = false;
  std::string adapt = "bradford";
  int jpeg_quality = 95;
  // Dithering.
  std::string dither;  // method name
  int levels = 0;      // per channel; 0: not given
  bool serpentine = false;
  std::string amount = "100";
  bool dither_encoded = false, dither_linear = false;
  int halftone = 0;
  std::string screen;  // ANGLE,LPI
  double dpi = 300;
  std::string angles;  // C,M,Y,K
  bool separations = false;
  int blue_noise_size = 64;
  std::uint64_t seed = 1;
  double quality_sigma = 1.0;  // px, for the reported dither quality
  OutputOptions output;
  // Options whose defaults are also values, to tell whether they were given.
  const CLI::Option *amount_option = nullptr, *dpi_option = nullptr,
                    *blue_noise_size_option = nullptr, *seed_option = nullptr,
                    *quality_sigma_option = nullptr, *stride_option = nullptr,
                    *scan_option = nullptr;
};

// More frames than any colour-cycling animation needs (a cycle of N
// entries repeats after N frames; several repeat after the least common
// multiple of theirs), and few enough to hold their palettes.
constexpr std::int64_t kMaxFrames = 100000;

bool given(const CLI::Option* option) {
  return option != nullptr && option->count() > 0;
}

bool is_raw_name(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".raw" || ext == ".RAW" || ext == ".bin";
}

// "Working on it" on stderr, but only when stderr is a terminal and the work
// has taken over a second: a bar when the fraction done is known, else the
// time spent. Silent in pipes and scripts.
class Progress {
 public:
  explicit Progress(std::string what) : what_(std::move(what)) {
    if (!isatty(STDERR_FILENO)) return;
    thread_ = std::thread([this] {
      const auto start = std::chrono::steady_clock::now();
      bool shown = false;
      while (!done_.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (seconds < 1 || done_.load()) continue;
        const double f = fraction_.load();
        if (f >= 0) {
          const int filled = static_cast<int>(f * 30);
          std::fprintf(stderr, "\r%s [%s%s] %3d%%", what_.c_str(), std::string(filled, '#').c_str(),
                       std::string(30 - filled, ' ').c_str(), static_cast<int>(f * 100));
        } else {
          std::fprintf(stderr, "\r%s ... %.1f s", what_.c_str(), seconds);
        }
        std::fflush(stderr);
        shown = true;
      }
      if (shown) std::fprintf(stderr, "\r\033[K");
    });
  }
  ~Progress() {
    done_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void set(double fraction) { fraction_ = fraction; }

 private:
  std::string what_;
  std::atomic<bool> done_{false};
  std::atomic<double> fraction_{-1};
  std::thread thread_;
};

Palette palette_by_name_or_file(const std::string& spec) {
  if (Result<Palette> builtin = builtin_palette(spec)) return *builtin;
  if (fs::exists(spec)) return take(read_palette_file(spec)).palette;
  throw InputError("unknown palette '" + spec + "': expected a number of colours (1-256), a " +
                   "built-in palette (" +
                   fmt::format("{}", fmt::join(builtin_palette_names(), ", ")) +
                   ") or a palette file (.gpl, .pal, .hex)");
}

LumaWeights luma_by_name(const std::string& name) {
  if (name == "space") return LumaWeights::Space;
  if (name == "rec601" || name == "601") return LumaWeights::Rec601;
  if (name == "rec709" || name == "709") return LumaWeights::Rec709;
  throw InputError("unknown luma weights '" + name + "': expected space, rec601 or rec709");
}

void describe(Report& r, const std::string& prefix, const ImageLayout& layout,
              const ImageDescription& d, const std::string& file) {
  r.text(prefix + "file", file);
  r.text(prefix + "format", std::string(layout.format.name));
  r.counts(prefix + "size", {layout.width, layout.height});
  r.count(prefix + "stride", layout.stride);
  r.count(prefix + "bytes", layout.size_bytes());
  if (d.palette && layout.format.is_indexed())
    r.count(prefix + "palette", d.palette->size());
  else
    r.undefined(prefix + "palette");
  r.text(prefix + "space", d.space.name);
}

void describe(Report& r, const std::string& prefix, ConstImageView v, const std::string& file) {
  describe(r, prefix, v.layout(), ImageDescription::of(v), file);
}

// --amount P: a percentage 0–100, with or without '%'.
double diffusion_amount(std::string text) {
  if (!text.empty() && text.back() == '%') text.pop_back();
  const double p = parse_numbers(text, 1, "--amount")[0];
  if (p < 0 || p > 100) throw InputError("--amount " + text + ": a percentage from 0 to 100");
  return p / 100;
}

DitherOptions dither_options(const Options& o, const ConvertOptions& convert_options) {
  DitherOptions d;
  d.method = take(dither_method_by_name(o.dither), "--dither");
  if (o.dither_encoded && o.dither_linear)
    throw InputError("--encoded and --linear: choose one domain for dithering");
  if (o.dither_encoded) d.domain = Domain::Encoded;
  if (o.dither_linear) d.domain = Domain::Linear;
  d.serpentine = o.serpentine;
  d.amount = diffusion_amount(o.amount);
  if (o.halftone != 0) d.halftone_size = o.halftone;
  if (!o.screen.empty()) {
    const std::vector<double> v = parse_numbers(o.screen, 2, "--screen");
    d.screen.angle_degrees = v[0];
    d.screen.lines_per_inch = v[1];
  }
  d.screen.dots_per_inch = o.dpi;
  d.blue_noise_size = o.blue_noise_size;
  d.blue_noise_seed = o.seed;
  d.luma = convert_options.luma;
  d.luma_domain = convert_options.luma_domain;
  d.threads = convert_options.threads;
  return d;
}

// An opaque result of at most 256 colours, n levels in each channel, goes
// into a PNG as the indexed image it is (at the smallest depth that holds
// the n³ colours), unless --format says otherwise.
bool levels_go_indexed(const Options& o, const DitherTarget& target, const PixelFormat& dithered) {
  return target.kind == DitherTarget::Kind::Levels && !dithered.has_alpha() && dithered.is_rgb() &&
         o.format.empty() && !is_raw_name(o.out) &&
         target.levels * target.levels * target.levels <= 256 && file_type_by_extension(o.out) &&
         *file_type_by_extension(o.out) == FileType::PNG;
}

// The colours of n levels in each of R, G and B (dither.hpp's codes
// round(k·255/(n − 1))), as a palette of n³ entries, for n³ ≤ 256.
Palette level_palette(int n) {
  std::vector<std::uint8_t> codes;
  for (int k = 0; k < n; ++k)
    codes.push_back(static_cast<std::uint8_t>((k * 510 + n - 1) / (2 * (n - 1))));
  std::vector<Rgba8> entries;
  for (std::uint8_t r : codes)
    for (std::uint8_t g : codes)
      for (std::uint8_t b : codes) entries.push_back({r, g, b, 255});
  return take(Palette::make(std::move(entries)));
}

// Dithering options that the method or target in hand would not use are
// refused, not ignored: a script that passes them has a mistake to hear of.
void refuse_options_that_do_not_apply(const Options& o, DitherMethod method, bool format_given) {
  const auto refuse = [](bool bad, const std::string& message) {
    if (bad) throw InputError(message);
  };
  // The method table says which methods read which options.
  for (const auto& [given_here, setting, flags] :
       {std::tuple{o.serpentine, DitherSetting::Serpentine, "--serpentine goes"},
        {given(o.amount_option), DitherSetting::Amount, "--amount goes"},
        {o.halftone != 0, DitherSetting::HalftoneSize, "--halftone N goes"},
        {!o.screen.empty() || given(o.dpi_option), DitherSetting::Screen, "--screen and --dpi go"},
        {given(o.blue_noise_size_option) || given(o.seed_option), DitherSetting::BlueNoise,
         "--blue-noise-size and --seed go"}}) {
    if (!given_here || dither_method_reads(method, setting)) continue;
    throw InputError(std::string(flags) + " with --dither " +
                     alternatives(dither_methods_reading(setting)));
  }
  refuse(!(o.quality_sigma > 0 && o.quality_sigma <= 1000),  // NaN fails too
         "--quality-sigma: the blur in pixels, above 0 and at most 1000");
  refuse(o.levels != 0 && !o.palette.empty(),
         "--levels and --palette: give the levels or the palette to dither to");
  if (o.separations)
    for (const auto& [bad, name] : {std::pair{o.levels != 0, "--levels"},
                                    {!o.palette.empty(), "--palette"},
                                    {format_given, "--format"},
                                    {o.dither_linear, "--linear"},
                                    {o.dither_encoded, "--encoded"}})
      refuse(bad, std::string(name) +
                      " does not apply to --separations (plates are screened from code values "
                      "to one bit each)");
}

// The target of --dither without --palette: --levels N per channel, a pixel
// format of fewer bits (--format), or 1-bit grey.
DitherTarget dither_target(const Options& o, bool format_is_input) {
  const bool format_given = !o.format.empty() && !format_is_input;
  if (o.levels != 0 && format_given)
    throw InputError("--levels and --format: give the levels or the format to dither to");
  if (o.levels != 0) return DitherTarget::per_channel(o.levels);
  if (format_given)
    return DitherTarget::pixel_format(take(pixel_format_by_name(o.format), "--format"));
  return DitherTarget::grey(2);
}

// out.png → out-C.png for the cyan plate.
fs::path plate_name(const fs::path& out, char plate) {
  return out.parent_path() /
         fmt::format("{}-{}{}", out.stem().string(), plate, out.extension().string());
}

// Frame k's file name: out.png → out-0003.png.
fs::path frame_name(const fs::path& out, std::int64_t k, std::int64_t frames) {
  const int digits = std::max(4, static_cast<int>(std::to_string(frames - 1).size()));
  return out.parent_path() /
         fmt::format("{}-{:0{}}{}", out.stem().string(), k, digits, out.extension().string());
}

// --dither screen --separations: four plates, OUT-C … OUT-K, each in its ink
// at its own screen angle.
int write_separations(const Options& o, ConstImageView image, const DitherOptions& d,
                      Report& report) {
  if (d.method != DitherMethod::Screen)
    throw InputError("--separations screens CMYK plates: it goes with --dither screen");
  CMYKScreenOptions s;
  if (!o.angles.empty()) {
    const std::vector<double> a = parse_numbers(o.angles, 4, "--angles");
    std::copy(a.begin(), a.end(), s.angles_degrees.begin());
  }
  s.lines_per_inch = d.screen.lines_per_inch;
  s.dots_per_inch = d.screen.dots_per_inch;
  const bool raw = is_raw_name(o.out);
  Progress progress("screening plates");
  CMYKPlanes plates = take(screen_CMYK(image, s));
  constexpr char kPlates[] = {'C', 'M', 'Y', 'K'};
  // All four plates or none. Image files are renamed into place together,
  // once all four are written (an existing plate survives a failure); raw
  // dumps are committed one by one, so the ones written go on a failure.
  std::vector<std::string> names;
  ImageFileGroup group;
  for (int i = 0; i < 4; ++i) {
    const fs::path name = plate_name(o.out, kPlates[i]);
    const ConstImageView plate = std::as_const(plates.planes[static_cast<std::size_t>(i)]).view();
    std::optional<Error> failed;
    if (raw) {
      if (Result<std::size_t> w = write_raw(name, plate); !w) failed = w.error();
    } else {
      if (Result<WriteReport> w = group.add(name, plate); !w) failed = w.error();
    }
    if (failed) {
      if (raw)
        for (const std::string& done : names) {
          std::error_code ignored;
          fs::remove(done, ignored);
        }
      fail(*failed);
    }
    names.push_back(name.string());
  }
  if (!raw) take(group.commit());
  report.count("plates", 4);
  report.text("plate_c", names[0]);
  report.text("plate_m", names[1]);
  report.text("plate_y", names[2]);
  report.text("plate_k", names[3]);
  if (o.describe || o.output.json) report.write(stdout, o.output);
  return 0;
}

// The output's pixel format: --format (which names the raw input's format
// when --in-format does not), INDEXED8 for a palette, else the pixels' own.
// A palette's colours go into a --format without one as they are (a
// posterised RGB888, or GREY1's two levels of them), not into INDEXED8
// in its place.
PixelFormat output_format(const Options& o, const PixelFormat& pixels, bool palette,
                          bool format_is_input) {
  PixelFormat format = pixels;
  const bool format_given = !o.format.empty() && !format_is_input;
  if (format_given) format = take(pixel_format_by_name(o.format), "--format");
  if (palette && !format.is_indexed() && !format_given) format = formats::INDEXED8;
  // A packed frame-buffer format read raw goes into a file as the nearest
  // format files hold, unless --format asked for it.
  if (!is_raw_name(o.out) && (o.format.empty() || format_is_input))
    format = unpacked_format(format);
  return format;
}

// Options of dithering given without --dither.
void refuse_dither_options(const Options& o) {
  for (const auto& [set, name] : {std::pair{o.levels != 0, "--levels"},
                                  {o.serpentine, "--serpentine"},
                                  {given(o.amount_option), "--amount"},
                                  {o.halftone != 0, "--halftone"},
                                  {!o.screen.empty(), "--screen"},
                                  {given(o.dpi_option), "--dpi"},
                                  {o.separations, "--separations"},
                                  {!o.angles.empty(), "--angles"},
                                  {given(o.blue_noise_size_option), "--blue-noise-size"},
                                  {given(o.seed_option), "--seed"},
                                  {given(o.quality_sigma_option), "--quality-sigma"},
                                  {o.dither_encoded, "--encoded"},
                                  {o.dither_linear, "--linear"}})
    if (set) throw InputError(std::string(name) + " needs --dither METHOD");
}

// --stride and --scan lay out a raw output; --stride is also a raw input's
// stride when the output is a file and --in-stride is not given. Given for
// nothing they would do, they are refused rather than ignored.
void refuse_layout_options(const Options& o) {
  if (o.out.empty() || is_raw_name(o.out)) return;
  const bool raw_in = o.raw || is_raw_name(o.in);
  if (given(o.scan_option))
    throw InputError("--scan " + o.scan + ": only a raw output (.raw) has a row order; " + o.out +
                     " is an image file (--in-scan orders a raw input)");
  if (given(o.stride_option) && (!raw_in || o.in_stride != 0))
    throw InputError("--stride " + std::to_string(o.stride) + ": only a raw dump has a stride; " +
                     o.out + " is an image file" + (raw_in ? " (--in-stride is the input's)" : ""));
}

int run(const Options& o) {
  refuse_layout_options(o);
  if (!o.out.empty()) refuse_overwriting_an_input({o.in}, o.out, o.in_place);
  const ConvertOptions convert_options = [&] {
    ConvertOptions c;
    c.luma = luma_by_name(o.luma);
    c.luma_domain = o.luma_encoded ? Domain::Encoded : Domain::Linear;
    c.adaptation = take(adaptation_method_by_name(o.adapt), "--adapt");
    // --match gamma-rgb, linear-rgb and rgb exist for dithering only, where
    // one of them is the default (dither.hpp says why); quantising stays in
    // OKLab.
    const bool rgb_match = o.match == "rgb" || o.match == "gamma-rgb" || o.match == "linear-rgb";
    if (rgb_match && o.dither.empty())
      throw InputError("--match " + o.match +
                       ": only for --dither to a palette; mapping measures in oklab or lab");
    c.match = o.match.empty() || rgb_match ? MatchSpace::OKLab
                                           : take(match_space_by_name(o.match), "--match");
    c.zero_alpha = o.keep_emissive ? ZeroAlpha::KeepEmissive : ZeroAlpha::Clear;
    c.threads = o.threads;
    return c;
  }();

  // Read: a reader of the rows; the whole image only where the work needs it.
  std::optional<ImageReader> reader;
  ImageLayout in_layout;
  const bool raw_in = o.raw || is_raw_name(o.in);
  if (raw_in) {
    if (o.width == 0 || o.height == 0)
      throw InputError(o.in + ": a raw dump needs --width and --height");
    const std::string name = !o.in_format.empty() ? o.in_format : o.format;
    if (name.empty()) throw InputError(o.in + ": a raw dump needs --in-format (or --format)");
    const PixelFormat format = take(pixel_format_by_name(name), "--in-format");
    const std::size_t stride = o.in_stride != 0 ? o.in_stride : (is_raw_name(o.out) ? 0 : o.stride);
    const ScanOrder order =
        take(scan_order_by_name(o.in_scan.empty() ? "linear" : o.in_scan), "--in-scan");
    in_layout = take(make_layout(o.width, o.height, format, stride, order), o.in);
    reader.emplace(take(ImageReader::open_raw(o.in, in_layout)));
    if (format.is_indexed()) {
      if (o.in_palette.empty())
        throw InputError(o.in + ": an indexed raw dump needs --in-palette NAME|FILE");
      reader->set_palette(palette_by_name_or_file(o.in_palette));
    }
  } else {
    reader.emplace(take(ImageReader::open(o.in, ReadLimits{o.max_pixels})));
    in_layout = take(make_layout(reader->width(), reader->height(), reader->description().format));
  }
  std::size_t notes_printed = 0;
  const auto print_notes = [&] {
    const std::vector<std::string>& notes = reader->notes();
    for (; notes_printed < notes.size(); ++notes_printed)
      fmt::print(stderr, "colourconv: {}\n", printable(notes[notes_printed]));
  };
  print_notes();

  Report report;
  describe(report, o.out.empty() ? "" : "in_", in_layout, reader->description(), o.in);
  if (!raw_in) report.text(o.out.empty() ? "space_from" : "in_space_from", reader->space_detail());
  if (o.out.empty()) {
    if (!o.describe) throw InputError("image needs an output file (or --describe to describe IN)");
    report.write(stdout, o.output);
    return 0;
  }

  // A plain change of space or format streams the file by strips: one plan
  // from the input to what the output file stores.
  const bool streams = o.palette.empty() && o.dither.empty() && o.cycles.empty() && o.frames == 0 &&
                       o.save_palette.empty();
  if (streams) {
    refuse_dither_options(o);
    const ImageDescription& in = reader->description();
    const bool format_is_input = raw_in && o.in_format.empty();
    const RgbSpace space = o.to.empty() ? in.space : take(rgb_space_by_name(o.to), "--to");
    const PixelFormat format = output_format(o, in.format, false, format_is_input);
    const bool raw_out = is_raw_name(o.out);
    const ScanOrder out_order = take(scan_order_by_name(o.scan), "--scan");
    const ImageLayout out_layout =
        take(make_layout(reader->width(), reader->height(), format, raw_out ? o.stride : 0,
                         raw_out ? out_order : ScanOrder::linear()),
             o.out);
    const ImageDescription out{format, space, format.is_indexed() ? in.palette : nullptr};
    std::optional<ImageWriter> writer;
    if (raw_out) {
      writer.emplace(take(ImageWriter::create_raw(o.out, out_layout, space, out.palette)));
    } else {
      WriteOptions w;
      w.convert = convert_options;
      w.jpeg_quality = o.jpeg_quality;
      writer.emplace(take(ImageWriter::create(o.out, reader->width(), reader->height(), out, w)));
    }
    const Pipeline plan = take(Pipeline::make(in, writer->stored(), convert_options));
    WriteReport written;
    {
      Progress progress("converting");
      written = take(convert_stream(*reader, plan, *writer,
                                    {convert_options.threads, [&](double f) { progress.set(f); }}));
    }
    print_notes();
    if (!raw_out) report.text("space_tag", written.space_tag);
    const ImageDescription& stored = writer->stored();
    describe(
        report, "out_",
        raw_out ? out_layout : take(make_layout(reader->width(), reader->height(), stored.format)),
        stored, o.out);
    if (o.describe || o.output.json) report.write(stdout, o.output);
    return 0;
  }
  // Dithering streams too, when nothing needs the whole image: no quality
  // figure (--json, --describe), no float copy in another space (--to), no
  // palette to make, no cycling; screens with separations stay whole.
  const bool palette_is_count =
      !o.palette.empty() && o.palette.find_first_not_of("0123456789") == std::string::npos;
  if (!o.dither.empty() && !o.separations && !o.describe && !o.output.json && o.to.empty() &&
      !palette_is_count && o.cycles.empty() && o.frames == 0 && o.save_palette.empty()) {
    const bool format_is_input = raw_in && o.in_format.empty();
    refuse_options_that_do_not_apply(o, take(dither_method_by_name(o.dither), "--dither"),
                                     !o.format.empty() && !format_is_input);
    if (!o.angles.empty()) throw InputError("--angles goes with --separations");
    const ImageDescription& in = reader->description();
    const DitherOptions d = dither_options(o, convert_options);
    std::optional<Palette> palette;
    if (!o.palette.empty()) palette = palette_by_name_or_file(o.palette);
    const DitherTarget target =
        !palette ? dither_target(o, format_is_input)
        : o.match.empty()
            ? DitherTarget::to_palette(*palette)
            : DitherTarget::to_palette(*palette, take(palette_match_by_name(o.match), "--match"));
    const bool in_alpha = in.format.has_alpha() || (in.palette && in.palette->has_alpha());
    const PixelFormat dithered = take(dither_output_format(in.format, in_alpha, target));
    if (!palette && levels_go_indexed(o, target, dithered)) palette = level_palette(target.levels);
    const PixelFormat format = output_format(o, dithered, palette.has_value(), format_is_input);
    const ImageDescription out{format, in.space,
                               palette ? std::make_shared<const Palette>(*palette) : nullptr};
    const bool raw_out = is_raw_name(o.out);
    const ImageLayout out_layout = take(
        make_layout(reader->width(), reader->height(), format, raw_out ? o.stride : 0,
                    raw_out ? take(scan_order_by_name(o.scan), "--scan") : ScanOrder::linear()),
        o.out);
    std::optional<ImageWriter> writer;
    if (raw_out) {
      writer.emplace(take(ImageWriter::create_raw(o.out, out_layout, in.space, out.palette)));
    } else {
      WriteOptions w;
      w.convert = convert_options;
      w.jpeg_quality = o.jpeg_quality;
      writer.emplace(take(ImageWriter::create(o.out, reader->width(), reader->height(), out, w)));
    }
    {
      Progress progress("dithering");
      take(dither_stream(*reader, target, d, *writer, [&](double f) { progress.set(f); }));
    }
    print_notes();
    return 0;
  }

  Image image = take(reader->read_rest());
  print_notes();

  // The target space and format.
  const RgbSpace space = o.to.empty() ? image.space() : take(rgb_space_by_name(o.to), "--to");
  std::optional<Palette> palette;
  std::optional<QuantiseQuality> quality;
  std::optional<Image> quantised;  // the image mapped by the quantiser
  std::optional<DitherQuality> dither_figure;
  const bool dithering = !o.dither.empty();
  const bool format_is_input = raw_in && o.in_format.empty();
  if (!dithering) {
    refuse_dither_options(o);
  } else {
    refuse_options_that_do_not_apply(o, take(dither_method_by_name(o.dither), "--dither"),
                                     !o.format.empty() && !format_is_input);
  }
  if (!o.palette.empty() || dithering) {
    // Colours are matched and dithered in the output's space: with --to, in
    // a float copy converted to it first.
    ConstImageView in_space = std::as_const(image).view();
    Image converted;
    if (!o.to.empty()) {
      converted =
          take(Image::make(image.width(), image.height(),
                           image.format().alpha == AlphaKind::Premultiplied
                               ? formats::RGBA32F_PRE  // α = 0 light kept for --keep-emissive
                           : image.format().has_alpha() ? formats::RGBA32F
                                                        : formats::RGB32F));
      converted.set_space(space);
      take(convert(in_space, converted.view(), convert_options));
      in_space = std::as_const(converted).view();
    }
    // --palette: a count to quantise to, or a palette's name or file (none
    // when only dithering to levels or a format).
    const bool count =
        !o.palette.empty() && o.palette.find_first_not_of("0123456789") == std::string::npos;
    if (count) {
      QuantiseOptions q;
      if (o.palette.size() > 3 || std::stoul(o.palette) < 1 || std::stoul(o.palette) > 256)
        throw InputError("--palette " + o.palette + ": a palette has 1 to 256 colours");
      q.colours = std::stoul(o.palette);
      q.method = take(quantise_method_by_name(o.palette_method), "--palette-method");
      q.space = convert_options.match;
      q.threads = convert_options.threads;
      q.report_quality = o.describe || o.output.json;  // the figures are reported only there
      q.map_image = !dithering;
      Progress progress("quantising");
      Quantisation result = take(quantise(in_space, q));
      palette = result.palette;
      quality = result.quality;
      quantised = std::move(result.mapped);
    } else if (!o.palette.empty()) {
      palette = palette_by_name_or_file(o.palette);
    }
    if (dithering) {
      const DitherOptions d = dither_options(o, convert_options);
      report.text("dither", std::string(dither_method_info(d.method).name));
      // Plates are screened from code values (screen_CMYK), whatever the default.
      report.text("dither_domain",
                  !o.separations && dither_domain(d) == Domain::Linear ? "linear" : "encoded");
      if (o.separations) return write_separations(o, in_space, d, report);
      if (!o.angles.empty()) throw InputError("--angles goes with --separations");
      const DitherTarget target =
          !palette ? dither_target(o, format_is_input)
          : o.match.empty()
              ? DitherTarget::to_palette(*palette)
              : DitherTarget::to_palette(*palette, take(palette_match_by_name(o.match), "--match"));
      if (palette)
        report.text("dither_match",
                    std::string(palette_match_name(dither_palette_match(target, d))));
      Progress progress("dithering");
      Image dithered = take(dither(in_space, target, d));
      dithered.set_space(space);
      if (!palette && levels_go_indexed(o, target, dithered.format()))
        palette = level_palette(target.levels);
      if (o.describe || o.output.json)
        dither_figure = take(dither_quality(in_space, std::as_const(dithered).view(),
                                            o.quality_sigma, convert_options),
                             "--quality-sigma");
      image = std::move(dithered);
    } else {
      Progress progress("mapping to the palette");
      Image mapped = quantised ? std::move(*quantised)
                               : take(map_to_palette(in_space, *palette, convert_options.match,
                                                     convert_options.threads));
      mapped.set_space(space);
      image = std::move(mapped);
    }
  }

  const PixelFormat format = output_format(o, image.format(), palette.has_value(), format_is_input);

  const bool raw_out = is_raw_name(o.out);
  const bool cycling = !o.cycles.empty() || o.frames > 0;
  const ScanOrder out_order = take(scan_order_by_name(o.scan), "--scan");
  std::shared_ptr<const Palette> out_palette;
  if (palette)
    out_palette = std::make_shared<const Palette>(*palette);
  else if (format.is_indexed() && image.palette())
    out_palette = std::make_shared<const Palette>(*image.palette());
  // A file is converted once, straight to what its type stores.
  std::optional<ImageWriter> writer;
  ImageDescription target{format, space, format.is_indexed() ? out_palette : nullptr};
  if (!raw_out && !cycling) {
    WriteOptions w;
    w.convert = convert_options;
    w.jpeg_quality = o.jpeg_quality;
    writer.emplace(take(ImageWriter::create(o.out, image.width(), image.height(), target, w)));
    target = writer->stored();
  }
  Image out = take(Image::make(image.width(), image.height(), target.format, raw_out ? o.stride : 0,
                               raw_out ? out_order : ScanOrder::linear()));
  out.set_space(target.space);
  if (target.palette) out.set_palette(*target.palette);
  {
    Progress progress("converting");
    ConvertOptions with_progress = convert_options;
    with_progress.progress = [&](double f) { progress.set(f); };
    take(convert(std::as_const(image).view(), out.view(), with_progress));
  }

  // The palette file is written after the image, so that an image that
  // fails leaves no palette of it; what could refuse it is checked first.
  std::optional<PaletteFile> palette_file;
  if (!o.save_palette.empty()) {
    if (!out.palette()) throw InputError("--save-palette: the output has no palette");
    take(palette_file_format(o.save_palette), o.save_palette);
    palette_file.emplace();
    palette_file->palette = *out.palette();  // before cycling changes it
  }

  // Write: cycling frames, a raw dump, or a file.
  if (cycling) {
    if (!out.palette())
      throw InputError(!format.is_indexed() && palette
                           ? "--cycle needs an indexed output; --format " + o.format +
                                 " holds no palette (leave --format out, or name an indexed one)"
                           : std::string("--cycle needs an indexed output (give --palette)"));
    if (o.cycles.empty()) throw InputError("--frames needs --cycle START:END:STEPS");
    std::vector<CycleSpec> specs;
    for (const std::string& c : o.cycles) specs.push_back(take(cycle_spec_by_name(c), "--cycle"));
    const std::int64_t frames = o.frames > 0 ? o.frames : 1;
    std::vector<Palette> palettes;
    for (std::int64_t k = 0; k < frames; ++k)
      palettes.push_back(take(cycle_frame(*out.palette(), specs, k), "--cycle"));
    if (fs::path(o.out).extension() == ".gif") {
      take(write_gif_animation(o.out, std::as_const(out).view(), palettes, o.delay));
    } else {
      // All the frames or none: each is renamed into place once every one is written.
      Progress progress("writing frames");
      ImageFileGroup group;
      for (std::int64_t k = 0; k < frames; ++k) {
        progress.set(static_cast<double>(k) / static_cast<double>(frames));
        out.set_palette(palettes[static_cast<std::size_t>(k)]);
        WriteOptions w;
        w.convert = convert_options;
        take(group.add(frame_name(o.out, k, frames), std::as_const(out).view(), w));
      }
      take(group.commit());
    }
    report.count("frames", static_cast<std::uint64_t>(frames));
  } else if (raw_out) {
    take(write_raw(o.out, std::as_const(out).view()));
  } else {
    take(writer->write_rows(std::as_const(out).view()));
    report.text("space_tag", take(writer->finish()).space_tag);
  }
  if (palette_file) take(write_palette_file(o.save_palette, *palette_file), o.save_palette);
  describe(report, "out_", std::as_const(out).view(), o.out);
  if (quality) {
    report.number("mean_delta_e_2000", quality->mean_delta_E_2000);
    report.number("p95_delta_e_2000", quality->p95_delta_E_2000);
  }
  if (dither_figure) {
    report.number("dither_mean_delta_e_2000", dither_figure->mean_delta_E00);
    report.number("dither_quality_sigma_px", dither_figure->sigma_pixels);
  }
  if (o.describe || o.output.json) report.write(stdout, o.output);
  return 0;
}

}  // namespace

Command image_command() {
  return {
      "image", "Convert frame buffers and image files: spaces, pixel formats, palettes, cycling",
      [](CLI::App& app) -> Action {
        auto o = std::make_shared<Options>();
        app.add_option("IN", o->in, "Input image file, or a raw dump (.raw, or --raw)")->required();
        app.add_option("OUT", o->out,
                       "Output: an image file (.png .tif .jpg .exr .bmp .tga), a raw dump (.raw), "
                       "or with --cycle numbered frames / an animated .gif");
        app.add_option("--to", o->to, "Convert to this RGB space (default: keep the input's)")
            ->option_text("SPACE");
        app.add_option("--format", o->format,
                       "Pixel format of the output (colourconv list: pixel_formats); for a raw "
                       "input without --in-format, the input's")
            ->option_text("FORMAT");
        o->stride_option = app.add_option("--stride", o->stride,
                                          "Row stride in bytes of a raw output (default: tight)")
                               ->check(whole_number_at_least(0))
                               ->option_text("BYTES");
        o->scan_option =
            app.add_option("--scan", o->scan,
                           "Row order of a raw output: linear, interleave:N, zx-spectrum")
                ->option_text("ORDER");
        app.add_flag("--raw", o->raw,
                     "IN is a raw dump, described by --width --height --in-format");
        app.add_option("--width", o->width, "Width of a raw input")
            ->check(whole_number_at_least(0))
            ->option_text("PIXELS");
        app.add_option("--height", o->height, "Height of a raw input")
            ->check(whole_number_at_least(0))
            ->option_text("PIXELS");
        app.add_option("--in-format", o->in_format, "Pixel format of a raw input")
            ->option_text("FORMAT");
        app.add_option("--in-stride", o->in_stride, "Row stride of a raw input (default: tight)")
            ->check(whole_number_at_least(0))
            ->option_text("BYTES");
        app.add_option("--in-scan", o->in_scan, "Row order of a raw input")->option_text("ORDER");
        app.add_option("--in-palette", o->in_palette, "Palette of an indexed raw input")
            ->option_text("NAME|FILE");
        app.add_option("--palette", o->palette,
                       "Quantise to N colours, or map to a built-in palette or a palette file")
            ->option_text("N|NAME|FILE");
        app.add_option("--palette-method", o->palette_method,
                       "Quantiser: median-cut, octree or kmeans (default)")
            ->option_text("METHOD");
        app.add_option("--match", o->match,
                       "Where palette colours are compared: oklab (default) or lab; with --dither "
                       "also gamma-rgb (error diffusion's default), linear-rgb (ordered "
                       "dithering's in linear light) and rgb (code values, the default with "
                       "--encoded)")
            ->option_text("SPACE");
        app.add_option("--save-palette", o->save_palette, "Write the palette (.gpl, .pal, .hex)")
            ->option_text("FILE");
        app.add_option("--cycle", o->cycles,
                       "Rotate CLUT entries START..END by STEPS a frame (repeatable)")
            ->option_text("START:END:STEPS");
        app.add_option("--frames", o->frames,
                       fmt::format("Frames of colour cycling to render, 1 to {}", kMaxFrames))
            ->check(whole_number_at_least(1))  // 0 or −5 is no count, not "not given"
            ->check(CLI::Validator(
                [](std::string& text) -> std::string {
                  // Each frame is a palette held and a file or GIF frame
                  // written: 10¹² of them was accepted and taken in memory.
                  return std::stoull(text) > static_cast<unsigned long long>(kMaxFrames)
                             ? fmt::format("expected at most {} frames, not {}", kMaxFrames, text)
                             : std::string();
                },
                ""))
            ->option_text("N");
        app.add_option("--delay", o->delay, "GIF frame delay in centiseconds (default 10)")
            ->option_text("CS")
            ->check(CLI::Range(0, 65535));
        app.add_option("--luma", o->luma,
                       "Weights for colour to grey: space (default), rec601, rec709")
            ->option_text("WEIGHTS");
        app.add_flag("--luma-encoded", o->luma_encoded,
                     "Apply the luma weights to encoded values (video Y') instead of linear light");
        app.add_option("--adapt", o->adapt,
                       "Chromatic adaptation between whites (default bradford)")
            ->option_text("METHOD");
        app.add_option("--jpeg-quality", o->jpeg_quality, "JPEG quality 1-100 (default 95)")
            ->check(CLI::Range(1, 100));
        app.add_flag("--keep-emissive", o->keep_emissive,
                     "When pre-multiplied pixels change space, keep the light of those with "
                     "alpha 0 (glow) instead of clearing them");
        app.add_option("--dither", o->dither,
                       "Dither (colourconv list: dither_methods): to 1-bit grey, or to --levels, "
                       "--palette or a --format of fewer bits")
            ->option_text("METHOD");
        app.add_option("--levels", o->levels, "Dither to N levels per channel (2-256)")
            ->check(whole_number_at_least(2))  // 0 is no level count, not "not given"
            ->option_text("N");
        app.add_flag("--serpentine", o->serpentine,
                     "Error diffusion: scan odd rows right to left, the kernel mirrored");
        o->amount_option =
            app.add_option("--amount", o->amount,
                           "Error diffusion: the percentage of each error diffused (default 100)")
                ->option_text("P");
        app.add_flag("--encoded", o->dither_encoded,
                     "Dither code values (ImageMagick's way; default for ordered methods)");
        app.add_flag("--linear", o->dither_linear,
                     "Dither in linear light, keeping the average light (default for error "
                     "diffusion)");
        app.add_option("--halftone", o->halftone, "With --dither halftone: the N of N×N patterns")
            ->check(whole_number_at_least(1))
            ->option_text("N");
        app.add_option("--screen", o->screen,
                       "With --dither screen: angle in degrees and lines per inch (default 45,60)")
            ->option_text("ANGLE,LPI");
        o->dpi_option =
            app.add_option("--dpi", o->dpi, "Device dots per inch for --screen (default 300)")
                ->option_text("D");
        app.add_flag("--separations", o->separations,
                     "With --dither screen: CMYK plates OUT-C, OUT-M, OUT-Y, OUT-K");
        app.add_option("--angles", o->angles,
                       "Plate screen angles for --separations (default 15,75,0,45)")
            ->option_text("C,M,Y,K");
        o->blue_noise_size_option =
            app.add_option("--blue-noise-size", o->blue_noise_size,
                           "With --dither blue-noise: the mask's side, 4 to 256 (default 64)")
                ->option_text("N");
        o->seed_option = app.add_option("--seed", o->seed,
                                        "With --dither blue-noise: the mask's seed (default 1)")
                             ->check(whole_number_at_least(0))
                             ->option_text("N");
        o->quality_sigma_option =
            app.add_option("--quality-sigma", o->quality_sigma,
                           "With --dither and --json: the blur (px) of the reported quality, "
                           "default 1; about a screen's cell size to judge halftones")
                ->option_text("S");
        app.add_option("--threads", o->threads,
                       "Worker threads for the pixel work: 0 = every core (the default), 1 = "
                       "this thread only; the output is the same for every count")
            ->check(whole_number_at_least(0))
            ->option_text("N");
        add_max_pixels_option(app, o->max_pixels);
        app.add_flag("--in-place", o->in_place,
                     "Let OUT be IN: the input is replaced once the output is complete (without "
                     "it, OUT naming IN is refused)");
        app.add_flag("--describe", o->describe,
                     "Print format, size, stride, bytes, palette size and space (of IN alone "
                     "when OUT is not given)");
        add_output_options(app, o->output);
        app.footer(
            "Examples:\n"
            "  colourconv image photo.png out.png --to display-p3\n"
            "  colourconv image photo.png fb.raw --format RGB565 --stride 1024\n"
            "  colourconv image fb.raw out.png --raw --width 320 --height 240 --in-format RGB565\n"
            "  colourconv image photo.png out.png --palette 16 --save-palette out.gpl\n"
            "  colourconv image ocean.png waves.gif --palette ocean.gpl --cycle 2:5:1 --frames 4\n"
            "  colourconv image photo.png dots.png --dither floyd-steinberg\n"
            "  colourconv image photo.png out.png --dither bayer8 --palette 16\n"
            "  colourconv image photo.png fb.raw --dither floyd-steinberg --format RGB565\n"
            "  colourconv image photo.png plate.png --dither screen --separations --dpi 600\n"
            "Writes go to a temporary file renamed into place: an error leaves no output.");
        return [o] { return run(*o); };
      }};
}

}  // namespace colourconv::cli
