// colourconv composite FG BG OUT: Porter–Duff compositing of one image (or a
// single colour) onto another, written in the background's pixel format.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <tuple>

#include "arguments.hpp"
#include "colourconv/fb/composite.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "colourconv/fb/io/image_stream.hpp"
#include "command.hpp"
#include "message.hpp"

namespace colourconv::cli {
namespace {

using namespace colourconv::fb;

struct Options {
  std::vector<std::string> files;  // FG BG OUT, or BG OUT with --colour
  std::string op = "src-over";
  std::string offset = "0,0";
  std::string opacity = "1";
  bool linear = false, encoded = false;
  std::string colour;
  bool describe = false;
  bool in_place = false;  // OUT may be FG or BG
  unsigned threads = 0;   // 0: every core
  std::uint64_t max_pixels = ReadLimits::kDefaultMaxPixels;
  OutputOptions output;
};

// "X,Y": two whole numbers, either may be negative.
std::pair<std::ptrdiff_t, std::ptrdiff_t> parse_offset(const std::string& text) {
  const auto fail = [&] {
    return InputError(
        "--offset '" + text +
        "': expected X,Y, two whole numbers of pixels (negative allowed), e.g. 10,-5");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) throw fail();
  std::ptrdiff_t v[2];
  const std::string_view parts[2] = {std::string_view(text).substr(0, comma),
                                     std::string_view(text).substr(comma + 1)};
  for (int i = 0; i < 2; ++i) {
    std::string_view p = parts[i];
    if (!p.empty() && p.front() == '+') p.remove_prefix(1);
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v[i]);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size()) throw fail();
  }
  return {v[0], v[1]};
}

double parse_opacity(const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !(v >= 0) ||
      !(v <= 1))
    throw InputError("--opacity '" + text + "': expected a number from 0 to 1");
  return v;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// "R,G,B" or "R,G,B,A" (0–1, straight, encoded in the background's space),
// or hex "#rrggbb" / "#rrggbbaa" (the # may be left out).
RgbaF parse_colour(const std::string& text) {
  const std::string what = "--colour '" + text + "'";
  std::string_view hex = text;
  if (!hex.empty() && hex.front() == '#') hex.remove_prefix(1);
  const bool all_hex =
      !hex.empty() && std::all_of(hex.begin(), hex.end(), [](char c) { return hex_digit(c) >= 0; });
  if (all_hex && text.find(',') == std::string::npos) {
    if (hex.size() != 6 && hex.size() != 8)
      throw InputError(what + ": expected #rrggbb or #rrggbbaa, or R,G,B[,A] from 0 to 1");
    float v[4] = {0, 0, 0, 1};
    for (std::size_t i = 0; i < hex.size() / 2; ++i)
      v[i] = static_cast<float>(hex_digit(hex[2 * i]) * 16 + hex_digit(hex[2 * i + 1])) / 255.0f;
    return {v[0], v[1], v[2], v[3]};
  }
  const std::size_t commas = static_cast<std::size_t>(std::count(text.begin(), text.end(), ','));
  const std::vector<double> v = parse_numbers(text, commas == 3 ? 4 : 3, "--colour");
  for (const double x : v)
    if (x < 0 || x > 1) throw InputError(what + ": each of R, G, B and A is a number from 0 to 1");
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
          v.size() == 4 ? static_cast<float>(v[3]) : 1.0f};
}

void describe(Report& r, const std::string& prefix, ConstImageView v, const std::string& file) {
  r.text(prefix + "file", file);
  r.text(prefix + "format", std::string(v.format().name));
  r.counts(prefix + "size", {v.width(), v.height()});
  r.text(prefix + "space", v.space().name);
}

int run(const Options& o) {
  const bool with_colour = !o.colour.empty();
  if (o.files.size() != (with_colour ? 2u : 3u))
    throw InputError(
        with_colour
            ? "composite --colour needs BG OUT (two files), not " + std::to_string(o.files.size())
            : "composite needs FG BG OUT (three files), not " + std::to_string(o.files.size()));
  // Everything that can be checked before reading is checked first.
  CompositeOptions options;
  options.op = take(composite_operator_by_name(o.op), "--op");
  std::tie(options.x, options.y) = parse_offset(o.offset);
  if (with_colour && (options.x != 0 || options.y != 0))
    throw InputError("--offset places a foreground image: a --colour covers all of BG");
  options.opacity = parse_opacity(o.opacity);
  options.domain = o.linear ? Domain::Linear : Domain::Encoded;
  options.convert.threads = o.threads;
  const std::optional<RgbaF> colour =
      with_colour ? std::optional<RgbaF>(parse_colour(o.colour)) : std::nullopt;
  const std::string& bg_name = o.files[with_colour ? 0 : 1];
  const std::string& out_name = o.files.back();
  take(file_type_by_extension(out_name), out_name);
  refuse_overwriting_an_input(std::vector<std::string>(o.files.begin(), o.files.end() - 1),
                              out_name, o.in_place);

  // FG is decoded on a thread of its own (decoding is serial within a file),
  // strip by strip, while BG streams through below: a strip of BG waits only
  // for the rows of FG it covers. With --threads 1, FG is read first.
  std::optional<ImageReader> fg_reader;
  Image fg_image;
  if (!with_colour) {
    fg_reader.emplace(take(
        ImageReader::open(o.files[0], ReadLimits{o.max_pixels})));  // the reader names the file
    const ImageDescription& d = fg_reader->description();
    fg_image = take(Image::make(fg_reader->width(), fg_reader->height(), d.format));
    fg_image.set_space(d.space);
    if (d.palette) fg_image.set_palette(*d.palette);
    for (const std::string& note : fg_reader->notes())
      fmt::print(stderr, "colourconv: {}\n", printable(note));
  }
  std::atomic<std::size_t> fg_rows_read{0};
  std::optional<Error> fg_failure;
  const auto read_fg = [&] {
    const std::size_t fh = fg_image.height(), strip = 64;
    for (std::size_t y0 = 0; y0 < fh; y0 += strip) {
      const std::size_t n = std::min(strip, fh - y0);
      Result<ImageView> rows = fg_image.view().crop(0, y0, fg_image.width(), n);
      Result<bool> ok = rows ? fg_reader->read_rows(*rows) : Result<bool>(rows.error());
      if (!ok) {
        fg_failure = ok.error();
        fg_rows_read.store(SIZE_MAX, std::memory_order_release);  // wakes the waiter
        fg_rows_read.notify_all();
        return;
      }
      fg_rows_read.store(y0 + n, std::memory_order_release);
      fg_rows_read.notify_all();
    }
  };
  std::thread fg_thread;
  if (fg_reader) {
    if (o.threads == 1)
      read_fg();
    else
      fg_thread = std::thread(read_fg);
  }
  struct Join {
    std::thread& t;
    ~Join() {
      if (t.joinable()) t.join();
    }
  } join_fg{fg_thread};
  // FG's rows [0, rows) decoded, or its error.
  const auto wait_for_fg = [&](std::size_t rows) {
    for (std::size_t got = fg_rows_read.load(std::memory_order_acquire); got < rows;
         got = fg_rows_read.load(std::memory_order_acquire))
      fg_rows_read.wait(got, std::memory_order_acquire);
    if (fg_rows_read.load(std::memory_order_acquire) == SIZE_MAX) fail(*fg_failure);
  };
  ImageReader bg = take(ImageReader::open(bg_name, ReadLimits{o.max_pixels}));
  for (const std::string& note : bg.notes())
    fmt::print(stderr, "colourconv: {}\n", printable(note));
  const bool with_fg = fg_reader.has_value();

  Report report;
  if (with_fg)
    describe(report, "fg_", std::as_const(fg_image).view(), o.files[0]);
  else
    report.numbers("colour", {colour->r, colour->g, colour->b, colour->a});
  const ImageDescription bg_description = bg.description();
  const std::size_t w = bg.width(), h = bg.height();
  report.text("bg_file", bg_name);
  report.text("bg_format", std::string(bg_description.format.name));
  report.counts("bg_size", {w, h});
  report.text("bg_space", bg_description.space.name);

  const Compositor compositor =
      with_fg
          ? take(Compositor::make(std::as_const(fg_image).view(), bg_description, w, h, options))
          : take(Compositor::make(*colour, bg_description, w, h, options));
  // The FG rows that BG rows [0, end) cover: [0, end − y) clamped.
  const auto fg_rows_for = [&](std::size_t end) -> std::size_t {
    if (!with_fg) return 0;
    const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(end) - options.y;
    return static_cast<std::size_t>(
        std::clamp<std::ptrdiff_t>(last, 0, static_cast<std::ptrdiff_t>(fg_image.height())));
  };
  const CompositeReport& done = compositor.report();

  WriteOptions write_options;
  write_options.convert.threads = o.threads;
  ImageWriter out = take(ImageWriter::create(out_name, w, h, bg_description, write_options));
  // BG streams through by strips (read, composited, compressed while the
  // next strip is read) of 64 rows, which start the compression sooner than
  // 256 did (a Display P3 foreground over 1024² took 1.28× the same-space
  // time with 64, against 1.4× with 256). Where the file stores another
  // format or space, each strip is converted to it by one plan.
  const ImageDescription& stored = out.stored();
  const bool as_is =
      stored.format == bg_description.format && same_encoding(stored.space, bg_description.space);
  std::optional<Pipeline> to_file;
  if (!as_is) to_file.emplace(take(Pipeline::make(bg_description, stored, write_options.convert)));
  const std::size_t row = row_bytes(bg_description.format, w);
  const std::size_t rows = std::clamp<std::size_t>((std::size_t{4} << 20) / row, 1, 64);
  const auto strip_of = [&](const ImageDescription& d) {
    Image strip = take(Image::make(w, std::min(rows, h), d.format));
    strip.set_space(d.space);
    if (d.palette) strip.set_palette(*d.palette);
    return strip;
  };
  Image strip = strip_of(bg_description);
  std::optional<Image> converted;
  if (to_file) converted = strip_of(stored);
  for (std::size_t y0 = 0; y0 < h; y0 += rows) {
    const std::size_t n = std::min(rows, h - y0);
    const auto first_rows = [&](Image& image) {
      return n == image.height() ? image.view() : take(image.view().crop(0, 0, w, n));
    };
    const ImageView v = first_rows(strip);
    take(bg.read_rows(v));
    wait_for_fg(fg_rows_for(y0 + n));
    take(compositor.run(v, y0));
    if (to_file) {
      const ImageView c = first_rows(*converted);
      take(convert(*to_file, v, c, RunOptions{o.threads, nullptr, y0}));
      take(out.write_rows(c));
    } else {
      take(out.write_rows(v));
    }
  }
  wait_for_fg(with_fg ? fg_image.height() : 0);  // all of FG: a bad file is refused whole
  const WriteReport written = take(out.finish());

  report.text("op", std::string(composite_operator_name(options.op)));
  report.numbers("offset", {static_cast<double>(options.x), static_cast<double>(options.y)});
  report.number("opacity", options.opacity);
  report.text("domain", std::string(domain_name(options.domain)));
  if (done.width == 0) {
    report.undefined("overlap");
  } else {
    report.counts("overlap", {done.x, done.y, done.width, done.height});
  }
  report.text("path", done.path);
  report.text("out_file", out_name);
  report.text("out_format", std::string(bg_description.format.name));
  if (!as_is) report.text("stored_as", std::string(stored.format.name));
  report.text("space_tag", written.space_tag);
  if (o.describe || o.output.json) report.write(stdout, o.output);
  return 0;
}

std::string operator_help() {
  std::string text =
      "Operators (Porter & Duff 1984, Table 1: c = cA*FA + cB*FB on pre-multiplied colour and "
      "alpha, A = FG, B = BG):\n";
  for (const PorterDuff& p : kPorterDuff) {
    const auto factor = [](Factor f) -> std::string_view {
      switch (f) {
        case Factor::Zero:
          return "0";
        case Factor::One:
          return "1";
        case Factor::AlphaA:
          return "aA";
        case Factor::OneMinusAlphaA:
          return "1-aA";
        case Factor::AlphaB:
          return "aB";
        case Factor::OneMinusAlphaB:
          return "1-aB";
      }
      return "";
    };
    text += fmt::format("  {:<9} {:<9} FA = {:<5} FB = {}{}\n", p.name, p.paper_name, factor(p.fa),
                        factor(p.fb), p.op == CompositeOperator::Plus ? " (clamped to 1)" : "");
  }
  text += "  over      alias of src-over\n";
  return text;
}

}  // namespace

Command composite_command() {
  return {
      "composite",
      "Porter-Duff compositing of an image or a colour onto an image (--op src-over, alias "
      "over, by default)",
      [](CLI::App& app) -> Action {
        auto o = std::make_shared<Options>();
        app.add_option("FILES", o->files,
                       "FG BG OUT: the foreground, the background and the output image file "
                       "(BG OUT with --colour). OUT has BG's size and pixel format")
            ->expected(2, 3)
            ->type_name("FILE")
            ->required();
        app.add_option("--op", o->op, "The operator (below; default src-over)")->option_text("OP");
        app.add_option("--offset", o->offset,
                       "Where FG's top-left pixel lands on BG, in pixels; negative allowed; "
                       "no overlap leaves BG as it is (default 0,0)")
            ->option_text("X,Y");
        app.add_option("--opacity", o->opacity,
                       "Multiplies FG's colour and alpha, 0 to 1 (default 1)")
            ->option_text("A");
        auto* linear = app.add_flag("--linear", o->linear,
                                    "Composite in linear light: decode by BG's transfer "
                                    "function, composite, re-encode");
        auto* encoded = app.add_flag("--encoded", o->encoded,
                                     "Composite the encoded values as stored, as ImageMagick "
                                     "and browsers do (the default)");
        linear->excludes(encoded);
        app.add_option("--colour,--color", o->colour,
                       "Composite a single colour over all of BG instead of an FG image: "
                       "straight R,G,B[,A] from 0 to 1 in BG's space, or #rrggbb[aa]")
            ->option_text("COLOUR");
        app.add_option("--threads", o->threads,
                       "Worker threads: 0 = every core (the default), 1 = this thread only; "
                       "the output is the same for every count")
            ->option_text("N");
        add_max_pixels_option(app, o->max_pixels);
        app.add_flag("--in-place", o->in_place,
                     "Let OUT be FG or BG: it is replaced once the output is complete (without "
                     "it, OUT naming an input is refused)");
        app.add_flag("--describe", o->describe,
                     "Print the inputs, the operator, the overlap and the output");
        add_output_options(app, o->output);
        app.footer(operator_help() +
                   "Operators act only inside FG's rectangle (Cairo's bounded operators; "
                   "ImageMagick with -define compose:outside-overlay=false): outside it BG is "
                   "unchanged, whatever the operator. ImageMagick's names (Over, In, Out, "
                   "Atop, Copy) and the canvas's (source-over, destination-in, ...) are "
                   "accepted.\n"
                   "Examples:\n"
                   "  colourconv composite logo.png photo.png out.png --offset 20,20\n"
                   "  colourconv composite mask.png photo.png out.png --op dst-in\n"
                   "  colourconv composite photo.png out.png --colour '#00000080'\n"
                   "Writes go to a temporary file renamed into place: an error leaves no "
                   "output.");
        return [o] { return run(*o); };
      }};
}

}  // namespace colourconv::cli
