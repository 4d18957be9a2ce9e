// colourconv delta-e C1 C2: the colour difference of two colours.
#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include "arguments.hpp"
#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/difference/delta_e.hpp"
#include "command.hpp"

namespace colourconv::cli {
namespace {

struct Options {
  std::string first, second;
  std::string method = "2000";
  std::string space = "lab";
  std::string white = "D65";
  OutputOptions output;
};

// "a,b,c" (or space separated) in `space`, or a hex colour for hex.
std::vector<double> colour(const ColourSpace& space, const std::string& text,
                           std::string_view what) {
  if (space.kind == SpaceKind::hex) {
    const RGB c = take(parse_hex(text), std::string(what));
    return {c.R, c.G, c.B};
  }
  return parse_numbers(text, space.channels(), what);
}

int run(const Options& o) {
  const ColourSpace space = take(colour_space_by_name(o.space), "--space");
  const DeltaEMethod method = take(delta_e_method_by_name(o.method), "--method");
  ConversionOptions options;
  options.white = resolve_white(o.white, WhiteObserver{});  // the 1931 observer
  const bool ok = method == DeltaEMethod::ok;
  const Conversion conversion =
      take(Conversion::make(space, take(colour_space_by_name(ok ? "oklab" : "lab")), options));
  const ConvertedColour a = conversion.apply(colour(space, o.first, "C1"));
  const ConvertedColour b = conversion.apply(colour(space, o.second, "C2"));
  for (const auto& [c, name, text] : {std::tuple{&a, "C1", &o.first}, {&b, "C2", &o.second}})
    if (c->undefined)
      refuse_overflowing_colour(fmt::format("{} '{}'", name, *text), ok ? "OKLab" : "CIELAB");
  const Lab lab1{a.values[0], a.values[1], a.values[2]},
      lab2{b.values[0], b.values[1], b.values[2]};
  double d = 0;
  switch (method) {
    case DeltaEMethod::cie1976:
      d = delta_E_1976(lab1, lab2);
      break;
    case DeltaEMethod::cie1994:
      d = delta_E_1994(lab1, lab2);
      break;
    case DeltaEMethod::ciede2000:
      d = delta_E_2000(lab1, lab2);
      break;
    case DeltaEMethod::ok:
      d = delta_E_OK({a.values[0], a.values[1], a.values[2]},
                     {b.values[0], b.values[1], b.values[2]});
      break;
  }
  // Finite colours can still be too far apart for the formula's powers
  // (CIEDE2000 raises chroma to the 7th): no difference rather than nan.
  if (!std::isfinite(d))
    throw InputError(
        fmt::format("C1 '{}' and C2 '{}': their {} difference is not finite (a value "
                    "overflows); expected colours of a size the formula can carry",
                    o.first, o.second, name_of(method)));
  if (!o.output.json) {
    fmt::print("{}\n", format_number(d, o.output.precision));
    return 0;
  }
  Report r;
  const char* key = ok ? "OKLab" : "Lab";
  r.text("method", std::string(name_of(method)))
      .number("delta_E", d)
      .numbers(std::string(key) + "_1", {a.values[0], a.values[1], a.values[2]})
      .numbers(std::string(key) + "_2", {b.values[0], b.values[1], b.values[2]});
  r.write(stdout, o.output);
  return 0;
}

}  // namespace

Command delta_e_command() {
  return {"delta-e", "Colour difference of two colours (76, 94, 2000, OK)",
          [](CLI::App& app) -> Action {
            auto o = std::make_shared<Options>();
            app.footer(
                "C1 and C2 are values in --space (default lab, relative to --white), comma "
                "separated, e.g. 50,2.6772,-79.7751; or hex colours with --space hex. Methods: "
                "76 (CIE 1976, Euclidean in Lab), 94 (CIE 1994, graphic-arts constants; C1 is the "
                "reference), 2000 (CIEDE2000, Sharma, Wu & Dalal 2005; the default), ok "
                "(Euclidean in OKLab).");
            app.add_option("c1", o->first, "The first (reference) colour")
                ->required()
                ->option_text("C1");
            app.add_option("c2", o->second, "The second colour")->required()->option_text("C2");
            app.add_option("--method", o->method, "76, 94, 2000 (default) or ok")->option_text("M");
            app.add_option("--space", o->space, "Space of C1 and C2: lab (default), srgb, hex, ...")
                ->option_text("SPACE");
            app.add_option("--white", o->white, "White of Lab: x,y or a name (default D65)")
                ->option_text("WHITE");
            add_output_options(app, o->output);
            return [o] { return run(*o); };
          }};
}

}  // namespace colourconv::cli
