// colourconv describe COLOUR: chromaticity facts of one colour.
#include <cctype>

#include <fmt/format.h>

#include "arguments.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "command.hpp"
#include "facts.hpp"

namespace colourconv::cli {
namespace {

struct Options {
  std::string colour;
  std::string white = "D65";
  std::string observer = "1931";
  OutputOptions output;
};

struct Described {
  xy chromaticity;
  std::optional<double> Y;
};

// `x,y`, `xyz:X,Y,Z`, or an illuminant (name, daylight:T, planck:T, TK),
// which is integrated with the observer at 1 nm.
Described parse_colour(const std::string& text, const Observer& observer) {
  const std::string lower = [&] {
    std::string s = text;
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }();
  if (lower.rfind("xyz:", 0) == 0) {
    const std::vector<double> v = parse_numbers(std::string_view(text).substr(4), 3, "COLOUR xyz:");
    // The rule x,y input keeps (0 < y): for non-negative X, Y, Z it is Y > 0.
    if (!(v[0] >= 0 && v[1] > 0 && v[2] >= 0))
      throw InputError(fmt::format(
          "COLOUR '{}': expected non-negative X,Y,Z with Y > 0 (a chromaticity has y > 0)", text));
    return {XYZ_to_xy({v[0], v[1], v[2]}, {}), v[1]};
  }
  if (text.find(',') != std::string::npos) return {parse_xy(text, "COLOUR"), std::nullopt};
  if (!text.empty() &&
      (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '.' || text[0] == '-') &&
      std::tolower(static_cast<unsigned char>(text.back())) != 'k')
    throw InputError(
        fmt::format("COLOUR '{}': expected x,y (two numbers), xyz:X,Y,Z, an "
                    "illuminant name, daylight:T or a temperature such as 5000K",
                    text));
  Result<Illuminant> illuminant = illuminant_by_name(text);
  if (!illuminant)
    throw InputError(
        fmt::format("COLOUR: {}; or give x,y or xyz:X,Y,Z", illuminant.error().message));
  const XYZ white = take(illuminant_white_XYZ(illuminant->spd, observer));
  return {XYZ_to_xy(white, {}), std::nullopt};
}

int run(const Options& o) {
  Observer loaded_observer;
  const Observer& observer = parse_observer(o.observer, loaded_observer);
  const xy white = resolve_white(o.white, observer);
  const Described d = parse_colour(o.colour, observer);
  const xy& c = d.chromaticity;
  const uv u = xy_to_uv(c);
  const uv_prime up = xy_to_uv_prime(c);
  Report r;
  r.text("input", o.colour).text("observer", observer_key(observer));
  r.numbers("xy", {c.x, c.y});
  if (d.Y) r.numbers("xyY", {c.x, c.y, *d.Y});
  r.numbers("uv", {u.u, u.v})
      .numbers("uv_prime", {up.u, up.v})
      .numbers("white_xy", {white.x, white.y});
  add_wavelength_facts(r, c, white, observer);
  add_temperature_facts(r, c, observer);
  r.write(stdout, o.output);
  return 0;
}

}  // namespace

Command describe_command() {
  return {"describe", "Chromaticity facts: dominant wavelength, purity, CCT, Duv",
          [](CLI::App& app) -> Action {
            auto o = std::make_shared<Options>();
            app.footer(
                "Describe a chromaticity: xy, CIE 1960 uv, u'v', the dominant wavelength (or, for "
                "purples, the complementary wavelength) and excitation purity relative to --white, "
                "and the correlated colour temperature with Duv (Ohno 2013, refined on the "
                "Planckian locus computed from Planck's law with the observer). COLOUR is x,y; "
                "xyz:X,Y,Z; an illuminant (A, D65, F2, ...; its spectrum is integrated at 1 nm); "
                "daylight:T (CIE daylight at T kelvin); or a Planckian radiator, TK or planck:T.");
            app.add_option("colour", o->colour, "x,y | xyz:X,Y,Z | illuminant | daylight:T | TK")
                ->required()
                ->option_text("COLOUR");
            app.add_option("--white", o->white,
                           "Reference white: x,y or a name (with the 1931 observer D65 = "
                           "0.3127,0.3290 and D50 = 0.3457,0.3585; otherwise the CIE 15 white "
                           "for the observer); default D65")
                ->option_text("WHITE");
            app.add_option("--observer", o->observer,
                           "1931 (or 2), 1964 (or 10) or a CSV file of x_bar,y_bar,z_bar: the "
                           "spectral locus and the Planckian locus; default 1931")
                ->option_text("OBS");
            add_output_options(app, o->output);
            return [o] { return run(*o); };
          }};
}

}  // namespace colourconv::cli
