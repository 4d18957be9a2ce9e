// colourconv convert FROM TO [V ...] and colourconv matrix FROM TO.
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "arguments.hpp"
#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/gamut/gamut_mapping.hpp"
#include "command.hpp"

namespace colourconv::cli {
namespace {

struct SpaceOptions {
  std::string white = "D65";
  std::string adapt = "bradford";
  std::string observer = "1931";
  std::string rgb = "srgb";
};

struct ConvertOptions {
  std::string from, to;
  std::vector<std::string> values;
  SpaceOptions space;
  std::string cmyk = "normalised";
  double black = 1;
  double black_start = 0;
  std::optional<double> ink_limit;
  std::string gamut_map = "none";
  OutputOptions output;
};

// The spelling of each space's values as a JSON key.
std::string json_key(const ColourSpace& s) {
  switch (s.kind) {
    case SpaceKind::XYZ:
      return "XYZ";
    case SpaceKind::xyY:
      return "xyY";
    case SpaceKind::Lab:
      return "Lab";
    case SpaceKind::Luv:
      return "Luv";
    case SpaceKind::LCh_ab:
      return "LCh";
    case SpaceKind::LCh_uv:
      return "LCh_uv";
    case SpaceKind::OKLab:
      return "OKLab";
    case SpaceKind::OKLCh:
      return "OKLCh";
    case SpaceKind::HSV:
      return "HSV";
    case SpaceKind::HLS:
      return "HLS";
    case SpaceKind::CMY:
      return "CMY";
    case SpaceKind::CMYK:
      return "CMYK";
    case SpaceKind::hex:
      return "hex";
    case SpaceKind::RGB:
      return s.name == "srgb" ? "sRGB" : s.name;
    case SpaceKind::HLG:
      return s.name;
  }
  return s.name;
}

void add_space_options(CLI::App& app, SpaceOptions& o) {
  app.add_option("--white", o.white,
                 "White of XYZ, xyY, Lab, Luv and LCh: x,y or a name (default D65 = 0.3127,0.3290)")
      ->option_text("WHITE");
  app.add_option("--adapt", o.adapt,
                 "Chromatic adaptation when whites differ: bradford (default), cat02, von-kries, "
                 "xyz-scaling")
      ->option_text("CAT");
  app.add_option("--observer", o.observer, "Observer for named whites: 1931 (default) or 1964")
      ->option_text("OBS");
  app.add_option("--rgb", o.rgb, "RGB space under hsv, hls, cmy, cmyk and hex (default srgb)")
      ->option_text("SPACE");
}

struct Spaces {
  ColourSpace from, to;
  ConversionOptions options;
};

Spaces resolve(const std::string& from, const std::string& to, const SpaceOptions& o) {
  const WhiteObserver observer = parse_white_observer(o.observer);
  Result<RgbSpace> rgb = rgb_space_by_name(o.rgb);
  if (!rgb) throw InputError("--rgb: " + rgb.error().message);
  Spaces s;
  s.from = take(colour_space_by_name(from, *rgb), "FROM");
  s.to = take(colour_space_by_name(to, *rgb), "TO");
  s.options.white = resolve_white(o.white, observer);
  s.options.adaptation = take(adaptation_method_by_name(o.adapt), "--adapt");
  return s;
}

// One colour's values from its tokens; hex takes one token.
std::vector<double> colour_values(const ColourSpace& space, const std::vector<std::string>& tokens,
                                  std::string_view where) {
  if (space.kind == SpaceKind::hex) {
    if (tokens.size() != 1)
      throw InputError(fmt::format("{}: {} values; expected one hex colour such as #ff8800", where,
                                   tokens.size()));
    const RGB c = take(parse_hex(tokens[0]), std::string(where));
    return {c.R, c.G, c.B};
  }
  std::string joined;
  for (const std::string& t : tokens) joined += t + ' ';
  return parse_numbers(joined, space.channels(), where);
}

std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> tokens;
  std::string current;
  for (char ch : line) {
    if (ch == ',' || ch == ' ' || ch == '\t' || ch == '\r') {
      if (!current.empty()) tokens.push_back(current), current.clear();
    } else {
      current += ch;
    }
  }
  if (!current.empty()) tokens.push_back(current);
  return tokens;
}

int run_convert(const ConvertOptions& o) {
  Spaces s = resolve(o.from, o.to, o.space);
  s.options.cmyk.generation = take(black_generation_by_name(o.cmyk), "--cmyk");
  s.options.cmyk.black_fraction = o.black;
  s.options.cmyk.black_start = o.black_start;
  s.options.cmyk.ink_limit_percent = o.ink_limit;
  const Conversion conversion = take(Conversion::make(s.from, s.to, s.options));
  const GamutMapping mapping = take(gamut_mapping_by_name(o.gamut_map), "--gamut-map");
  std::optional<GamutMapper> mapper;
  if (mapping != GamutMapping::none) {
    if (!s.to.over_rgb())
      throw InputError(fmt::format(
          "--gamut-map {}: {} has no gamut to map into; expected an RGB-based TO (an RGB "
          "space, hsv, hls, cmy, cmyk or hex)",
          o.gamut_map, s.to.name));
    mapper.emplace(s.to.rgb, mapping, s.options.adaptation);
  }

  // Colours: from the arguments, channels() values each, or one a line from
  // standard input. Every colour is parsed before anything is printed.
  std::vector<std::vector<double>> inputs;
  std::vector<std::string> labels;  // "colour 2", "<stdin>:5": for messages
  if (!o.values.empty()) {
    const std::size_t per = s.from.kind == SpaceKind::hex ? 1 : s.from.channels();
    if (o.values.size() % per != 0)
      throw InputError(fmt::format("{} values given; {} takes {} per colour", o.values.size(),
                                   s.from.name, per));
    for (std::size_t i = 0; i < o.values.size(); i += per) {
      labels.push_back(fmt::format("colour {}", i / per + 1));
      inputs.push_back(
          colour_values(s.from,
                        std::vector<std::string>(o.values.begin() + static_cast<long>(i),
                                                 o.values.begin() + static_cast<long>(i + per)),
                        labels.back()));
    }
  } else {
    std::string line;
    for (std::size_t number = 1; std::getline(std::cin, line); ++number) {
      const std::vector<std::string> tokens = split_line(line);
      if (tokens.empty() || (tokens.front().rfind("#", 0) == 0 && s.from.kind != SpaceKind::hex))
        continue;  // blank lines and comments
      labels.push_back(fmt::format("<stdin>:{}", number));
      inputs.push_back(colour_values(s.from, tokens, labels.back()));
    }
  }

  // Every colour converted before anything is printed: finite values whose
  // result is not finite (1e308 in sRGB) are refused, not printed as inf or
  // nan, nor clamped into a hex code.
  struct Converted {
    ConvertedColour colour;
    bool mapped = false;
  };
  std::vector<Converted> results;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::vector<double>& in = inputs[i];
    // With a mapping: the target's linear RGB, mapped, then encoded.
    Converted r;
    if (mapper) {
      const Vector3 linear = conversion.to_linear_RGB(in);
      const Vector3 m = (*mapper)(linear);
      r.mapped = !(m == linear);
      r.colour = conversion.from_linear_RGB(m);
    } else {
      r.colour = conversion.apply(in);
    }
    if (r.colour.undefined) {
      std::string values;
      for (double v : in) values += (values.empty() ? "" : " ") + fmt::format("{}", v);
      refuse_overflowing_colour(fmt::format("{} ({})", labels[i], values), s.to.name);
    }
    results.push_back(r);
  }

  const std::string key = json_key(s.to);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::vector<double>& in = inputs[i];
    const ConvertedColour& c = results[i].colour;
    const bool mapped = results[i].mapped;
    const std::size_t n = s.to.channels();
    if (o.output.json) {
      Report r;
      if (s.from.kind == SpaceKind::hex)
        r.text("input", format_hex({in[0], in[1], in[2]}));
      else
        r.numbers("input", in);
      if (s.to.kind == SpaceKind::hex)
        r.text(key, format_hex({c.values[0], c.values[1], c.values[2]}));
      else
        r.numbers(key,
                  std::vector<double>(c.values.begin(), c.values.begin() + static_cast<long>(n)));
      if (s.to.over_rgb()) r.flag("out_of_gamut", c.out_of_gamut);
      if (mapper) r.flag("gamut_mapped", mapped);
      if (s.to.kind == SpaceKind::CMYK)
        r.flag("ink_limited", c.ink_limited).flag("colour_changed", c.colour_changed);
      r.write(stdout, o.output);
    } else if (s.to.kind == SpaceKind::hex) {
      fmt::print("{}\n", format_hex({c.values[0], c.values[1], c.values[2]}));
    } else {
      std::string line;
      for (std::size_t i = 0; i < n; ++i)
        line += (i ? " " : "") + format_number(c.values[i], o.output.precision);
      fmt::print("{}\n", line);
    }
  }
  return 0;
}

struct MatrixOptions {
  std::string from, to;
  SpaceOptions space;
  OutputOptions output;
};

int run_matrix(const MatrixOptions& o) {
  const Spaces s = resolve(o.from, o.to, o.space);
  Matrix3 m;
  std::string kind;
  if (s.from.kind == SpaceKind::RGB && s.to.kind == SpaceKind::RGB) {
    m = RGB_to_RGB_matrix(s.from.rgb, s.to.rgb, s.options.adaptation);
    kind = "RGB_to_RGB";
  } else if (s.from.kind == SpaceKind::RGB && s.to.kind == SpaceKind::XYZ) {
    m = RGB_to_XYZ_matrix(s.from.rgb, s.options.white, s.options.adaptation);
    kind = "RGB_to_XYZ";
  } else if (s.from.kind == SpaceKind::XYZ && s.to.kind == SpaceKind::RGB) {
    m = XYZ_to_RGB_matrix(s.to.rgb, s.options.white, s.options.adaptation);
    kind = "XYZ_to_RGB";
  } else {
    throw InputError(
        fmt::format("matrix {} {}: a 3x3 matrix exists between an RGB space and xyz "
                    "or between two RGB spaces (linear values)",
                    o.from, o.to));
  }
  if (o.output.json) {
    Report r;
    r.text("from", s.from.name).text("to", s.to.name).text("kind", kind);
    std::vector<double> flat;
    for (const auto& row : m.m) flat.insert(flat.end(), row.begin(), row.end());
    r.numbers("matrix", flat);
    r.write(stdout, o.output);
    return 0;
  }
  for (const auto& row : m.m)
    fmt::print("{} {} {}\n", format_number(row[0], o.output.precision),
               format_number(row[1], o.output.precision),
               format_number(row[2], o.output.precision));
  return 0;
}

}  // namespace

Command convert_command() {
  return {
      "convert", "Convert colours between spaces (values or stdin, one colour a line)",
      [](CLI::App& app) -> Action {
        auto o = std::make_shared<ConvertOptions>();
        app.footer(
            "Spaces: xyz, xyy, lab, luv, lch, lchuv, oklab, oklch, hsv, hls, cmy, cmyk, hex, "
            "and RGB spaces (srgb, srgb-linear, display-p3, adobe-rgb, rec709, rec2020, "
            "prophoto, cie-rgb, ntsc1953, each also NAME-linear, or "
            "rgb:xr,yr,xg,yg,xb,yb,WHITE[,TRANSFER]), and rec2100-hlg: an HLG signal through "
            "the BT.2100 HLG EOTF (inverse OETF, then the OOTF) of a 1000 cd/m2 display, or "
            "rec2100-hlg:LW[,LB] for peak LW and black LB in cd/m2, as display light relative "
            "to the peak (Y = 1; the transfer function hlg alone is the OETF, without the "
            "OOTF). Values are read from the arguments, or "
            "one colour a line (comma or space separated) from standard input. XYZ has Y = 1 "
            "for the white; RGB, CMY(K), S, V, L are 0-1; hue in degrees; hex is #rrggbb "
            "(the # may be left out, which a shell would take for a comment). Out-of-gamut "
            "results are printed as they are and flagged in --json (out_of_gamut), unless "
            "--gamut-map maps them into TO's RGB space: clip (clamp linear RGB to 0-1), white "
            "(toward the white along a line in xy at constant Y, then the luminance clipped), "
            "chroma (CSS Color 4: OKLCh chroma reduced at constant L and h, JND 0.02 dEOK, "
            "then clip); --json then adds gamut_mapped, true when the mapping moved the "
            "colour, and out_of_gamut describes the printed value.");
        app.add_option("from", o->from, "Space of the input")->required()->option_text("FROM");
        app.add_option("to", o->to, "Space of the output")->required()->option_text("TO");
        app.add_option("values", o->values, "Values of one or more colours")->option_text("V ...");
        add_space_options(app, o->space);
        app.add_option("--cmyk", o->cmyk,
                       "Black generation: normalised (default; C' = (C-K)/(1-K)), textbook "
                       "(C' = C-K), none")
            ->option_text("FORM");
        app.add_option("--black", o->black, "Fraction of min(C,M,Y) taken as K (default 1)")
            ->option_text("F");
        app.add_option("--black-start", o->black_start,
                       "No K while min(C,M,Y) is below S; K ramps up above it (default 0)")
            ->option_text("S");
        app.add_option("--ink-limit", o->ink_limit,
                       "Total ink coverage limit in %, e.g. 300, kept colorimetrically")
            ->option_text("P");
        app.add_option("--gamut-map", o->gamut_map,
                       "Map out-of-gamut colours into an RGB-based TO: clip, white, chroma "
                       "(default none)")
            ->option_text("METHOD");
        add_output_options(app, o->output);
        return [o] { return run_convert(*o); };
      }};
}

Command matrix_command() {
  return {"matrix", "The 3x3 matrix between RGB spaces, or an RGB space and XYZ",
          [](CLI::App& app) -> Action {
            auto o = std::make_shared<MatrixOptions>();
            app.footer(
                "RGB -> XYZ is the normalised primary matrix M (SMPTE RP 177) adapted to --white; "
                "XYZ -> RGB its inverse; RGB -> RGB is M2^-1 A M1 with the chromatic adaptation A "
                "(--adapt, Bradford by default) when the whites differ. Matrices act on linear "
                "values. Printed as three rows, or --json as a flat row-major array.");
            app.add_option("from", o->from, "An RGB space or xyz")->required()->option_text("FROM");
            app.add_option("to", o->to, "An RGB space or xyz")->required()->option_text("TO");
            add_space_options(app, o->space);
            add_output_options(app, o->output);
            return [o] { return run_matrix(*o); };
          }};
}

}  // namespace colourconv::cli
