// colourconv spectrum FILE|-: integrate a spectral CSV.
#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "arguments.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/spectral_csv.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "colourconv/models/lab.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/models/transfer.hpp"
#include "command.hpp"
#include "facts.hpp"
#include "message.hpp"

namespace colourconv::cli {
namespace {

struct RadiometricUnit {
  const char* radiometric;
  const char* photometric;
};
// Km·Σ P ȳ Δλ turns spectral radiometric quantities into photometric ones.
constexpr RadiometricUnit kUnits[] = {
    {"W/nm", "lm"},
    {"W/sr/nm", "cd"},
    {"W/m2/nm", "lx"},
    {"W/sr/m2/nm", "cd/m2"},
};

struct Options {
  std::string file;
  std::string illuminant = "D65";
  std::string observer = "1931";
  bool emissive = false;
  std::string units;
  OutputOptions output;
};

const RadiometricUnit& parse_units(const std::string& text) {
  for (const RadiometricUnit& u : kUnits)
    if (text == u.radiometric) return u;
  std::string expected;
  for (const RadiometricUnit& u : kUnits)
    expected += (expected.empty() ? "" : ", ") + std::string(u.radiometric);
  throw InputError(fmt::format(
      "--units '{}' is not a spectral radiometric unit; expected one of {}", text, expected));
}

std::optional<std::string> negative_values_warning(const SpectralTable& table, std::size_t column) {
  const std::vector<double>& v = table.columns[column];
  const auto count = std::count_if(v.begin(), v.end(), [](double x) { return x < 0; });
  if (count == 0) return std::nullopt;
  return fmt::format(
      "colourconv: warning: {}: column '{}' has {} negative value(s), the lowest {}; kept as "
      "measurement noise",
      table.source, table.names[column], count, *std::min_element(v.begin(), v.end()));
}

std::vector<std::pair<double, double>> spans(const std::vector<WavelengthSpan>& s) {
  std::vector<std::pair<double, double>> out;
  for (const WavelengthSpan& w : s) out.emplace_back(w.from_nm, w.to_nm);
  return out;
}

int run(const Options& o) {
  Observer loaded_observer;
  const Observer& observer = parse_observer(o.observer, loaded_observer);
  const Illuminant illuminant = parse_illuminant(o.illuminant);
  std::vector<std::string> warnings;
  const RadiometricUnit* unit = nullptr;
  if (!o.units.empty()) {
    if (!o.emissive) throw InputError("--units applies to emission spectra; add --emissive");
    unit = &parse_units(o.units);
    if (observer.field_degrees != 2)
      warnings.push_back(fmt::format(
          "colourconv: warning: absolute values with the {} observer have no photometric "
          "standing (Km is defined for the 1931 observer)",
          observer.name));
  }
  const SpectralTable table = take(load_spectral_csv(o.file));
  const ReflectanceIntegrator integrate =
      take(ReflectanceIntegrator::make(illuminant.spd, observer));
  const XYZ& white = integrate.white();
  const xy white_xy = XYZ_to_xy(white, {1.0 / 3, 1.0 / 3});
  const XYZ_to_linear_RGB to_sRGB(sRGB_space(), white, AdaptationMethod::bradford);

  // Every column is integrated before anything is printed, so that output
  // (and any warning) comes only when the whole input is good.
  std::vector<Spectrum> spectra;
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    spectra.push_back(
        take(Spectrum::from_samples(table.names[c], table.wavelengths_nm, table.columns[c]),
             table.source));
    if (auto w = negative_values_warning(table, c)) warnings.push_back(*w);
    if (spectra.back().resampled_from_irregular())
      warnings.push_back(fmt::format(
          "colourconv: note: {}: column '{}' has unevenly spaced wavelengths; resampled linearly "
          "to 1 nm",
          table.source, table.names[c]));
  }
  std::vector<Report> reports;
  for (const Spectrum& spectrum : spectra) {
    const Tristimulus t = o.emissive ? take(emission_to_XYZ(spectrum, observer), table.source)
                                     : take(integrate(spectrum), table.source);
    const XYZ& c = t.value;
    const xyY chromaticity = XYZ_to_xyY(c, white_xy);
    const uv_prime up = XYZ_to_uv_prime(c, white_xy);
    const Lab lab = XYZ_to_Lab(c, white);
    const Vector3 linear = to_sRGB(c);
    Report r;
    r.text("name", spectrum.name())
        .text("kind", o.emissive ? "emissive" : "reflective")
        .text("illuminant", illuminant.name)
        .text("observer", observer_key(observer))
        .numbers("XYZ", {c.X, c.Y, c.Z});
    if (unit) {
      const Tristimulus a = take(emission_to_XYZ_absolute(spectrum, observer), table.source);
      r.numbers("XYZ_absolute", {a.value.X, a.value.Y, a.value.Z})
          .text("XYZ_absolute_unit", unit->photometric)
          .flag("photometric", observer.field_degrees == 2);
    }
    r.numbers("xyY", {chromaticity.x, chromaticity.y, chromaticity.Y})
        .numbers("uv_prime", {up.u, up.v})
        .numbers("Lab", {lab.L, lab.a, lab.b})
        .numbers("sRGB", {sRGB_encode(linear[0]), sRGB_encode(linear[1]), sRGB_encode(linear[2])})
        .flag("out_of_gamut", out_of_gamut(linear));
    add_wavelength_facts(r, to_xy(chromaticity), white_xy, observer);
    if (o.emissive) add_temperature_facts(r, to_xy(chromaticity), observer);
    r.pairs("extrapolated_nm", spans(t.extrapolated));
    if (!o.emissive) r.pairs("illuminant_extrapolated_nm", spans(t.illuminant_extrapolated));
    reports.push_back(std::move(r));
  }
  for (const std::string& w : warnings) fmt::print(stderr, "{}\n", printable(w));
  for (std::size_t i = 0; i < reports.size(); ++i) {
    if (i > 0 && !o.output.json) fmt::print("\n");
    reports[i].write(stdout, o.output);
  }
  return 0;
}

}  // namespace

Command spectrum_command() {
  return {"spectrum", "Integrate a spectral CSV to XYZ, xyY, u'v', Lab and sRGB",
          [](CLI::App& app) -> Action {
            auto o = std::make_shared<Options>();
            app.footer(
                "Integrate each value column of a spectral CSV (header 'wavelength_nm,NAME...', "
                "wavelengths in nm, increasing) by summation at 1 nm over 360-830 nm (CIE "
                "15:2018), after Sprague interpolation of regularly spaced data (linear for CIE "
                "daylight) and extension by the end values. Reflectance or transmittance is "
                "integrated under --illuminant and normalised so the perfect reflector has Y = 1; "
                "with --emissive the spectrum is a light source, normalised to Y = 1 (or absolute "
                "with --units). Lab and dominant wavelength are relative to the illuminant's own "
                "white; sRGB is adapted from it to D65 by Bradford.");
            app.add_option("file", o->file, "Spectral CSV file, or - for standard input")
                ->required()
                ->option_text("FILE|-");
            app.add_option(
                   "--illuminant", o->illuminant,
                   "Illuminant and reference white: A, C, D50, D55, D65, D75, E, F1-F12, "
                   "daylight:T, planck:T, TK, or a CSV file (its first value column); default D65")
                ->option_text("NAME");
            app.add_option("--observer", o->observer,
                           "1931 (or 2), 1964 (or 10), or a CSV file "
                           "wavelength_nm,x_bar,y_bar,z_bar; default 1931")
                ->option_text("OBS");
            app.add_flag("--emissive", o->emissive,
                         "The spectrum is emitted light (adds CCT_K and Duv)");
            app.add_option("--units", o->units,
                           "Radiometric unit of an emission spectrum, for absolute photometric "
                           "values (Km = 683.002 lm/W): W/nm, W/sr/nm, W/m2/nm, W/sr/m2/nm")
                ->option_text("UNIT");
            add_output_options(app, o->output);
            return [o] { return run(*o); };
          }};
}

}  // namespace colourconv::cli
