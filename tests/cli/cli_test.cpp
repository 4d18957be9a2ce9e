// The colourconv command line, run as a user runs it: the built executable
// with real files, checked on stdout, stderr and exit status.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/cli_fixture.hpp"

namespace {

using namespace cli_test;
namespace fs = std::filesystem;

// Plain output as KEY → values.
std::map<std::string, std::vector<std::string>> parse_plain(const std::string& text) {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key, w;
    words >> key;
    std::vector<std::string> values;
    while (words >> w) values.push_back(w);
    out[key] = values;
  }
  return out;
}

std::vector<std::string> plain_keys(const std::string& text) {
  std::vector<std::string> keys;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) keys.push_back(line.substr(0, line.find(' ')));
  return keys;
}

int line_count(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// A reflectance of 1 everywhere: the perfect reflecting diffuser.
std::string perfect_reflector_csv() {
  std::string csv = "wavelength_nm,perfect\n";
  for (int wl = 380; wl <= 780; wl += 10) csv += fmt::format("{},1\n", wl);
  return csv;
}

// A message quotes what it was given, but as one printable line: control
// bytes escaped, and a huge value cut.
TEST_F(Cli, MessagesAreOnePrintableLine) {
  const Outcome esc = run({"convert", "srgb", "lab", "\x1b[31mred\rX", "0", "0"});
  EXPECT_EQ(esc.status, 2);
  EXPECT_EQ(esc.err.find('\x1b'), std::string::npos) << esc.err;
  EXPECT_EQ(esc.err.find('\r'), std::string::npos) << esc.err;
  EXPECT_NE(esc.err.find("\\x1b[31mred\\x0dX"), std::string::npos) << esc.err;
  EXPECT_EQ(std::count(esc.err.begin(), esc.err.end(), '\n'), 1) << esc.err;
  const Outcome huge = run({"convert", "srgb", "lab", std::string(100000, 'x'), "0", "0"});
  EXPECT_EQ(huge.status, 2);
  EXPECT_LE(huge.err.size(), 1100u);
  EXPECT_NE(huge.err.find("…"), std::string::npos);
  EXPECT_EQ(std::count(huge.err.begin(), huge.err.end(), '\n'), 1);
}

TEST_F(Cli, SpectrumPrintsEveryQuantityOnceAsKeyValueLines) {
  const Outcome r = run({"spectrum", example("orange_reflectance.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> expected = {"name",
                                             "kind",
                                             "illuminant",
                                             "observer",
                                             "XYZ",
                                             "xyY",
                                             "uv_prime",
                                             "Lab",
                                             "sRGB",
                                             "out_of_gamut",
                                             "dominant_wavelength_nm",
                                             "excitation_purity",
                                             "outside_locus",
                                             "extrapolated_nm",
                                             "illuminant_extrapolated_nm"};
  EXPECT_EQ(plain_keys(r.out), expected);
  const auto v = parse_plain(r.out);
  EXPECT_EQ(v.at("XYZ").size(), 3u);
  EXPECT_EQ(v.at("out_of_gamut"), std::vector<std::string>{"false"});
  // The example is tabulated 380–780 nm: the rest of 360–830 is extrapolated.
  EXPECT_EQ(v.at("extrapolated_nm"),
            (std::vector<std::string>{"360.000000", "380.000000", "780.000000", "830.000000"}));
  // D65 is tabulated 300–830 nm: nothing of it is extrapolated.
  EXPECT_EQ(v.at("illuminant_extrapolated_nm"), std::vector<std::string>{});
}

TEST_F(Cli, SpectrumJsonHasTheSameKeysAndValuesAsPlainOutput) {
  const Outcome plain = run({"spectrum", example("orange_reflectance.csv")});
  const Outcome json = run({"spectrum", example("orange_reflectance.csv"), "--json"});
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_EQ(line_count(json.out), 1);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(json.out);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, plain_keys(plain.out));
  const auto p = parse_plain(plain.out);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(j["XYZ"][i].get<double>(), std::stod(p.at("XYZ")[i]), 5e-7);
}

TEST_F(Cli, PerfectReflectorIsExactlyTheWhiteUnderEveryIlluminant) {
  const fs::path csv = write("perfect.csv", perfect_reflector_csv());
  for (const char* illuminant : {"D65", "A", "F11", "C", "D50"}) {
    for (const char* observer : {"1931", "1964"}) {
      const Outcome r = run({"spectrum", csv.string(), "--illuminant", illuminant, "--observer",
                             observer, "--precision", "12"});
      ASSERT_EQ(r.status, 0) << r.err;
      const auto v = parse_plain(r.out);
      EXPECT_EQ(v.at("Lab"),
                (std::vector<std::string>{"100.000000000000", "0.000000000000", "0.000000000000"}))
          << illuminant << ' ' << observer;
      EXPECT_EQ(v.at("sRGB"),
                (std::vector<std::string>{"1.000000000000", "1.000000000000", "1.000000000000"}))
          << illuminant << ' ' << observer;
      EXPECT_EQ(v.at("xyY")[2], "1.000000000000");
      EXPECT_EQ(v.at("dominant_wavelength_nm"), std::vector<std::string>{});  // achromatic
      EXPECT_EQ(v.at("excitation_purity"), std::vector<std::string>{"0.000000000000"});
    }
  }
}

TEST_F(Cli, PerfectReflectorUnderD65HasTheWhiteOfTheOneNanometreMethod) {
  // data/README.md self-check (b): D65 at 1 nm over 360–830 nm, 1931 observer,
  // x = 0.312727, y = 0.329023.
  const Outcome r = run({"spectrum", write("p.csv", perfect_reflector_csv()).string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto v = parse_plain(r.out);
  EXPECT_EQ(v.at("xyY")[0], "0.312727");
  EXPECT_EQ(v.at("xyY")[1], "0.329023");
}

TEST_F(Cli, SpectrumReadsStandardInput) {
  const Outcome from_file = run({"spectrum", example("orange_reflectance.csv")});
  const Outcome from_stdin = run({"spectrum", "-"}, read_file(example("orange_reflectance.csv")));
  ASSERT_EQ(from_stdin.status, 0) << from_stdin.err;
  EXPECT_EQ(from_stdin.out, from_file.out);
}

TEST_F(Cli, SpectrumIntegratesEachValueColumn) {
  const fs::path csv =
      write("two.csv", "wavelength_nm,grey,white\n400,0.5,1\n500,0.5,1\n600,0.5,1\n700,0.5,1\n");
  const Outcome r = run({"spectrum", csv.string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(line_count(r.out), 2);
  std::istringstream lines(r.out);
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  const auto grey = nlohmann::json::parse(first);
  const auto white = nlohmann::json::parse(second);
  EXPECT_EQ(grey["name"], "grey");
  EXPECT_EQ(white["name"], "white");
  // A flat reflectance scales the white: Y is exactly the factor.
  EXPECT_DOUBLE_EQ(grey["XYZ"][1].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(white["XYZ"][1].get<double>(), 1.0);
  EXPECT_EQ(grey["xyY"][0], white["xyY"][0]);

  const Outcome plain = run({"spectrum", csv.string()});
  EXPECT_EQ(plain.out.find("\n\nname white\n") != std::string::npos, true) << plain.out;
}

TEST_F(Cli, EmissionSpectrumAddsTemperature) {
  const Outcome r = run({"spectrum", example("white_led.csv"), "--emissive", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "emissive");
  EXPECT_DOUBLE_EQ(j["XYZ"][1].get<double>(), 1.0);
  ASSERT_TRUE(j.contains("CCT_K"));
  ASSERT_TRUE(j.contains("Duv"));
  // A phosphor white LED is a warm white: between 2500 K and 6500 K.
  EXPECT_GT(j["CCT_K"].get<double>(), 2500);
  EXPECT_LT(j["CCT_K"].get<double>(), 6500);
}

TEST_F(Cli, PlanckianEmissionGivesBackItsTemperature) {
  // Planck's law with c2 = 1.4388e-2 m·K, tabulated in the test at 5 nm.
  std::string csv = "wavelength_nm,planck_3000K\n";
  for (int wl = 360; wl <= 830; wl += 5) {
    const double lambda = wl * 1e-9;
    csv += fmt::format("{},{:.12e}\n", wl,
                       1e-12 / (std::pow(lambda, 5) * std::expm1(1.4388e-2 / (lambda * 3000))));
  }
  const Outcome r = run({"spectrum", write("planck.csv", csv).string(), "--emissive", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Sprague from 5 nm to 1 nm keeps the chromaticity within a few 1e-6, a
  // few hundredths of a kelvin at 3000 K.
  EXPECT_NEAR(j["CCT_K"].get<double>(), 3000, 0.1);
  EXPECT_NEAR(j["Duv"].get<double>(), 0, 1e-5);
}

TEST_F(Cli, AbsoluteEmissionUsesKm) {
  // 1 W/sr/m2/nm flat from 555 to 556 nm only would be awkward to tabulate;
  // a flat 1 W/(sr m2 nm) over the whole range instead gives
  // L = 683.002 · Σ ȳ · 1 nm = 683.002 · 106.8569171 cd/m² (data/README.md
  // self-check (a) for Σ ȳ).
  std::string csv = "wavelength_nm,flat\n";
  for (int wl = 360; wl <= 830; ++wl) csv += fmt::format("{},1\n", wl);
  const Outcome r = run({"spectrum", write("flat.csv", csv).string(), "--emissive", "--units",
                         "W/sr/m2/nm", "--json", "--precision", "4"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["XYZ_absolute"][1].get<double>(), 683.002 * 106.8569171, 1e-3);
  EXPECT_EQ(j["XYZ_absolute_unit"], "cd/m2");
  EXPECT_EQ(j["photometric"], true);

  const Outcome r10 = run({"spectrum", write("flat.csv", csv).string(), "--emissive", "--units",
                           "W/sr/m2/nm", "--observer", "1964", "--json"});
  ASSERT_EQ(r10.status, 0) << r10.err;
  EXPECT_EQ(nlohmann::json::parse(r10.out)["photometric"], false);
  EXPECT_NE(r10.err.find("no photometric standing"), std::string::npos) << r10.err;
}

TEST_F(Cli, NoisyNegativeEmissionIsAcceptedWithAWarning) {
  const fs::path csv =
      write("noise.csv", "wavelength_nm,lamp\n400,-0.001\n500,1\n600,1\n700,0.5\n");
  const Outcome r = run({"spectrum", csv.string(), "--emissive"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(line_count(r.err), 1);
  EXPECT_NE(r.err.find("warning"), std::string::npos);
  EXPECT_NE(r.err.find("negative"), std::string::npos);
}

TEST_F(Cli, UsersTablesOfTheSameFormReplaceTheBuiltIns) {
  const std::string data = std::string(COLOURCONV_SOURCE_DIR) + "/data/";
  const Outcome builtin = run({"spectrum", example("orange_reflectance.csv"), "--json"});
  const Outcome files =
      run({"spectrum", example("orange_reflectance.csv"), "--illuminant",
           data + "illuminant_d65.csv", "--observer", data + "cie1931_2deg_xyz.csv", "--json"});
  ASSERT_EQ(files.status, 0) << files.err;
  const auto a = nlohmann::json::parse(builtin.out);
  const auto b = nlohmann::json::parse(files.out);
  for (const char* key : {"XYZ", "xyY", "Lab", "sRGB", "dominant_wavelength_nm"})
    EXPECT_EQ(a[key], b[key]) << key;
}

TEST_F(Cli, NoCommandPrintsUsageToStderr) {
  const Outcome r = run({});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("Subcommands"), std::string::npos) << r.err;
}

TEST_F(Cli, ColoursOutsideTheLocusAreFlaggedNotRefused) {
  // (0.8, 0.2) lies beyond the red end of the locus and below the purple
  // line's end: no real light has it.
  const Outcome outside = run({"describe", "0.8,0.2", "--json"});
  ASSERT_EQ(outside.status, 0) << outside.err;
  const auto j = nlohmann::json::parse(outside.out);
  EXPECT_EQ(j["outside_locus"], true);
  EXPECT_GT(j["excitation_purity"].get<double>(), 1);
  const Outcome inside = run({"describe", "0.4,0.4", "--json"});
  EXPECT_EQ(nlohmann::json::parse(inside.out)["outside_locus"], false);
}

TEST_F(Cli, TheTenDegreeObserverUsesItsOwnWhite) {
  // data/whitepoints.csv (CIE 15:2004 Table T.3): D65 for 10° is
  // (0.31381, 0.33098); the 2° value (0.3127, 0.3290) would make D65 itself
  // look coloured to the 10° observer.
  const Outcome r = run({"describe", "0.31381,0.33098", "--observer", "1964", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["white_xy"], (nlohmann::json{0.31381, 0.33098}));
  EXPECT_EQ(j["excitation_purity"].get<double>(), 0);
}

TEST_F(Cli, ATableFileIsRecognisedWhateverTheCaseOfItsExtension) {
  const fs::path upper = write(
      "OBSERVER.CSV", read_file(std::string(COLOURCONV_SOURCE_DIR) + "/data/cie1931_2deg_xyz.csv"));
  const Outcome r = run({"describe", "A", "--observer", upper.string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  // data/README.md self-check (c): A at 1 nm with the 1931 table.
  EXPECT_NEAR(nlohmann::json::parse(r.out)["xy"][0].get<double>(), 0.447574, 5e-7);
}

TEST_F(Cli, ConvertPrintsOneLinePerColour) {
  const Outcome r = run({"convert", "srgb", "lab", "1", "1", "1", "0", "0", "0"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "100.000000 0.000000 0.000000\n0.000000 0.000000 0.000000\n");
}

TEST_F(Cli, ConvertReadsColoursFromStandardInput) {
  const Outcome args = run({"convert", "srgb", "xyz", "1", "0", "0", "0.2", "0.4", "0.6"});
  const Outcome in = run({"convert", "srgb", "xyz"}, "1,0,0\n\n# a comment\n0.2 0.4 0.6\n");
  ASSERT_EQ(in.status, 0) << in.err;
  EXPECT_EQ(in.out, args.out);
  EXPECT_EQ(line_count(in.out), 2);
}

TEST_F(Cli, ConvertNamesTheBadLineOfStandardInput) {
  const Outcome r = run({"convert", "srgb", "lab"}, "1,1,1\n0.5,oops,0.5\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");  // nothing is printed until every colour is read
  EXPECT_NE(r.err.find("<stdin>:2"), std::string::npos) << r.err;
  EXPECT_EQ(line_count(r.err), 1);
}

TEST_F(Cli, ConvertHexWithOrWithoutTheHash) {
  const Outcome a = run({"convert", "hex", "srgb", "#ff8800"});
  const Outcome b = run({"convert", "hex", "srgb", "FF8800"});
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out, "1.000000 0.533333 0.000000\n");  // 0x88/255
  EXPECT_EQ(run({"convert", "srgb", "hex", "1", "0.5", "0"}).out, "#ff8000\n");
}

TEST_F(Cli, ConvertJsonFlagsOutOfGamut) {
  // Rec.2020's green primary lies outside sRGB: negative red, flagged.
  const Outcome r = run({"convert", "rec2020", "srgb", "0", "1", "0", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["input"], (nlohmann::json{0.0, 1.0, 0.0}));
  EXPECT_TRUE(j["out_of_gamut"].get<bool>());
  EXPECT_LT(j["sRGB"][0].get<double>(), 0);
  const Outcome in = run({"convert", "srgb", "rec2020", "0", "1", "0", "--json"});
  EXPECT_FALSE(nlohmann::json::parse(in.out)["out_of_gamut"].get<bool>());
}

// rec2100-hlg: the HLG EOTF of a 1000 cd/m² display, relative to the peak.
// colour-science's eotf_BT2100_HLG_2((0.25, 0.50, 0.75)) is (12.49759413,
// 49.99037650, 158.94693786) cd/m² (test_itur_bt_2100.py); printed with 10
// decimals of the peak, each is good to 5e-8 cd/m² beside its 8 quoted ones.
TEST_F(Cli, ConvertRec2100HLGDecodesThroughTheEOTF) {
  const Outcome r =
      run({"convert", "rec2100-hlg", "rec2020-linear", "0.25", "0.5", "0.75", "--precision", "10"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream values(r.out);
  const double expected[3] = {12.49759413, 49.99037650, 158.94693786};
  for (double e : expected) {
    double v = 0;
    values >> v;
    EXPECT_NEAR(1000 * v, e, 1e-8 + 0.5e-10 * 1000);
  }
  // BT.2020 red at full drive needs a signal above 1: flagged, under its name.
  const Outcome red = run({"convert", "rec2020-linear", "rec2100-hlg", "1", "0", "0", "--json"});
  ASSERT_EQ(red.status, 0) << red.err;
  const auto j = nlohmann::json::parse(red.out);
  EXPECT_GT(j["rec2100-hlg"][0].get<double>(), 1);
  EXPECT_TRUE(j["out_of_gamut"].get<bool>());
}

TEST_F(Cli, ConvertToCMYKWithInkLimit) {
  const Outcome r =
      run({"convert", "srgb", "cmyk", "0", "0", "0.5", "--ink-limit", "250", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  double total = 0;
  for (const auto& v : j["CMYK"]) total += v.get<double>();
  EXPECT_LE(total, 2.5 + 1e-6);
  EXPECT_TRUE(j.contains("ink_limited"));
  const Outcome textbook =
      run({"convert", "srgb", "cmyk", "0.2", "0.4", "0.6", "--cmyk", "textbook"});
  // Course text: C = 1 − R, K = min(C, M, Y), C' = C − K.
  EXPECT_EQ(textbook.out, "0.400000 0.200000 0.000000 0.400000\n");
}

// Sharma, Wu & Dalal (2005) Table 1, pair 1: (50, 2.6772, −79.7751) and
// (50, 0, −82.7485), ΔE00 = 2.0425.
TEST_F(Cli, DeltaEOfTheFirstSharmaPair) {
  const Outcome r = run({"delta-e", "50,2.6772,-79.7751", "50,0,-82.7485", "--precision", "4"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "2.0425\n");
  const Outcome j =
      run({"delta-e", "#ff0000", "#ff0000", "--space", "hex", "--method", "ok", "--json"});
  ASSERT_EQ(j.status, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["delta_E"].get<double>(), 0);
  const Outcome e76 = run({"delta-e", "50,0,0", "50,3,4", "--method", "76"});
  EXPECT_EQ(e76.out, "5.000000\n");  // √(3² + 4²)
}

TEST_F(Cli, MatrixOfSRGBIsTheIECMatrix) {
  const Outcome r = run({"matrix", "srgb", "xyz", "--precision", "4"});
  ASSERT_EQ(r.status, 0) << r.err;
  // IEC 61966-2-1 (as colour-science quotes it, notes §6): 4 decimals.
  EXPECT_EQ(r.out, "0.4124 0.3576 0.1805\n0.2126 0.7152 0.0722\n0.0193 0.1192 0.9505\n");
  const Outcome j = run({"matrix", "srgb", "display-p3", "--json"});
  ASSERT_EQ(j.status, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["matrix"].size(), 9u);
  EXPECT_EQ(nlohmann::json::parse(j.out)["kind"], "RGB_to_RGB");
}

TEST_F(Cli, PrecisionSetsTheDecimals) {
  const Outcome r = run({"describe", "0.3127,0.3290", "--precision", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(parse_plain(r.out).at("xy"), (std::vector<std::string>{"0.313", "0.329"}));
}

TEST_F(Cli, DescribeTheD65WhiteFromItsChromaticity) {
  const Outcome r = run({"describe", "0.3127,0.3290", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // D65 from xy (0.3127, 0.3290): about 6504 K, the CCT CIE 15:2004 gives D65.
  EXPECT_NEAR(j["CCT_K"].get<double>(), 6504.3, 0.5);
  EXPECT_GT(j["Duv"].get<double>(), 0);                // daylight lies above the Planckian locus
  EXPECT_TRUE(j["dominant_wavelength_nm"].is_null());  // it is the white itself
  EXPECT_EQ(j["excitation_purity"].get<double>(), 0);
}

TEST_F(Cli, DescribeANamedIlluminantIntegratesItsSpectrum) {
  const Outcome a = run({"describe", "A", "--json"});
  ASSERT_EQ(a.status, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  // data/README.md self-check (c): A at 1 nm, 1931: x = 0.447574, y = 0.407439;
  // its CCT about 2856 K, illuminant A's nominal temperature (CIE 15:2004).
  EXPECT_NEAR(j["xy"][0].get<double>(), 0.447574, 5e-7);
  EXPECT_NEAR(j["xy"][1].get<double>(), 0.407439, 5e-7);
  EXPECT_NEAR(j["CCT_K"].get<double>(), 2855.5, 0.5);
  ASSERT_TRUE(j.contains("dominant_wavelength_nm"));

  // With the 10° observer: data/README.md gives x = 0.451174, y = 0.405937.
  const Outcome a10 = run({"describe", "A", "--observer", "10", "--json"});
  const auto j10 = nlohmann::json::parse(a10.out);
  EXPECT_NEAR(j10["xy"][0].get<double>(), 0.451174, 5e-7);
  EXPECT_NEAR(j10["xy"][1].get<double>(), 0.405937, 5e-7);
}

TEST_F(Cli, DescribeAPurpleGivesItsComplementaryWavelength) {
  // colour-science complementary_wavelength docstring: xy (0.37605506,
  // 0.24452225) against (0.3127, 0.3290) is a purple with λc = 509 nm
  // (nearest 1 nm sample; ours is interpolated).
  const Outcome r = run({"describe", "0.37605506,0.24452225", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("complementary_wavelength_nm")) << r.out;
  EXPECT_FALSE(j.contains("dominant_wavelength_nm"));
  EXPECT_NEAR(j["complementary_wavelength_nm"].get<double>(), 509, 0.5);
  // Farther than 0.05 from the Planckian locus a CCT has no meaning.
  EXPECT_TRUE(j["CCT_K"].is_null());
  EXPECT_LT(j["Duv"].get<double>(), -0.05);
}

TEST_F(Cli, DescribeAcceptsXYZAndTemperatures) {
  const Outcome xyz = run({"describe", "xyz:0.95047,1,1.08883", "--json"});
  ASSERT_EQ(xyz.status, 0) << xyz.err;
  EXPECT_EQ(nlohmann::json::parse(xyz.out)["xyY"][2], 1.0);

  const Outcome planck = run({"describe", "5000K", "--json"});
  ASSERT_EQ(planck.status, 0) << planck.err;
  EXPECT_NEAR(nlohmann::json::parse(planck.out)["CCT_K"].get<double>(), 5000, 1e-3);
  EXPECT_NEAR(nlohmann::json::parse(planck.out)["Duv"].get<double>(), 0, 1e-6);

  const Outcome daylight = run({"describe", "daylight:6500", "--json"});
  ASSERT_EQ(daylight.status, 0) << daylight.err;
  EXPECT_GT(nlohmann::json::parse(daylight.out)["Duv"].get<double>(), 0);
}

TEST_F(Cli, DescribeRelativeToAnotherWhite) {
  const Outcome r = run({"describe", "0.3457,0.3585", "--white", "D50", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["white_xy"], (nlohmann::json{0.3457, 0.3585}));
  EXPECT_EQ(j["excitation_purity"].get<double>(), 0);
}

TEST_F(Cli, ListNamesEverything) {
  const Outcome r = run({"list"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto v = parse_plain(r.out);
  EXPECT_EQ(v.at("observers"), (std::vector<std::string>{"1931", "1964"}));
  const std::vector<std::string>& illuminants = v.at("illuminants");
  for (const char* name : {"A", "C", "D50", "D55", "D65", "D75", "E", "F1", "F12"})
    EXPECT_NE(std::find(illuminants.begin(), illuminants.end(), name), illuminants.end()) << name;
  const Outcome json = run({"list", "--json"});
  ASSERT_EQ(json.status, 0);
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["illuminants"].get<std::vector<std::string>>(), illuminants);
  EXPECT_EQ(j["commands"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"convert", "spectrum", "describe", "matrix", "delta-e",
                                      "gamut", "image", "composite", "compare", "list"}));
  for (const char* method : {"threshold", "bayer8", "blue-noise", "halftone", "screen",
                             "floyd-steinberg", "jarvis-judice-ninke", "stucki", "atkinson",
                             "burkes", "sierra", "sierra-two-row", "sierra-lite"})
    EXPECT_NE(std::find(v.at("dither_methods").begin(), v.at("dither_methods").end(), method),
              v.at("dither_methods").end())
        << method;
  for (const char* format : {"RGB888", "BGR888", "RGB565", "INDEXED4", "RGBA32F"})
    EXPECT_NE(std::find(v.at("pixel_formats").begin(), v.at("pixel_formats").end(), format),
              v.at("pixel_formats").end())
        << format;
  EXPECT_NE(std::find(v.at("pixel_format_aliases").begin(), v.at("pixel_format_aliases").end(),
                      "drm:ARGB8888=BGRA8888"),
            v.at("pixel_format_aliases").end());
  for (const char* space :
       {"xyz", "lab", "oklch", "srgb", "display-p3", "srgb-linear", "cmyk", "hex"})
    EXPECT_NE(std::find(v.at("spaces").begin(), v.at("spaces").end(), space), v.at("spaces").end())
        << space;
}

TEST_F(Cli, CreditsAreThoseOfTheNotice) {
  const Outcome r = run({"list", "--credits"});
  ASSERT_EQ(r.status, 0);
  const std::string notice = read_file(std::string(COLOURCONV_SOURCE_DIR) + "/NOTICE");
  std::istringstream lines(r.out);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    EXPECT_NE(notice.find(line), std::string::npos) << "NOTICE lacks: " << line;
  }
  EXPECT_GE(count, 7);  // one per CIE dataset in data/README.md
  const Outcome version = run({"--version"});
  ASSERT_EQ(version.status, 0);
  EXPECT_NE(version.out.find("CC BY-SA 4.0"), std::string::npos);
  EXPECT_NE(version.out.find("10.25039/CIE.DS.xvudnb9b"), std::string::npos);
}

TEST_F(Cli, HelpExplainsEachCommand) {
  const Outcome r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  for (const char* command : {"spectrum", "describe", "list"})
    EXPECT_NE(r.out.find(command), std::string::npos) << command;
  const Outcome s = run({"spectrum", "--help"});
  EXPECT_EQ(s.status, 0);
  EXPECT_NE(s.out.find("--illuminant"), std::string::npos);
  EXPECT_NE(s.out.find("360-830 nm"), std::string::npos);
}

// Each bad input: exit status 2, exactly one line on stderr that contains
// `needle`, and nothing on stdout.
struct BadInput {
  const char* name;
  std::string csv;                // written to bad.csv when not empty
  std::vector<std::string> args;  // "{csv}" is replaced by its path
  std::string needle;
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const BadInput& input, std::ostream* os) {
  *os << input.name;
}

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CliBadInput, OneLineOnStderrAndExitStatus2) {
  const BadInput& p = GetParam();
  const fs::path csv = write("bad.csv", p.csv);
  std::vector<std::string> args = p.args;
  for (std::string& a : args)
    if (a == "{csv}") a = csv.string();
  const Outcome r = run(args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(p.needle), std::string::npos) << r.err;
}

const std::vector<std::string> kSpectrum = {"spectrum", "{csv}"};

INSTANTIATE_TEST_SUITE_P(
    Errors, CliBadInput,
    ::testing::Values(
        BadInput{"NonNumericCell", "wavelength_nm,a\n400,0.5\n410,abc\n", kSpectrum,
                 "bad.csv:3:2: 'abc' is not a number"},
        BadInput{"MissingHeader", "400,0.5\n410,0.6\n", kSpectrum, "bad.csv:1:1: missing header"},
        BadInput{"DecreasingWavelengths", "wavelength_nm,a\n400,0.5\n390,0.6\n", kSpectrum,
                 "bad.csv:3:1: wavelength 390 nm is below"},
        BadInput{"DuplicateWavelength", "wavelength_nm,a\n400,0.5\n400,0.6\n", kSpectrum,
                 "bad.csv:3:1: wavelength 400 nm repeats"},
        BadInput{"NaN", "wavelength_nm,a\n400,0.5\n410,NaN\n", kSpectrum,
                 "bad.csv:3:2: 'NaN' is not a finite number"},
        BadInput{"Inf", "wavelength_nm,a\n400,inf\n410,0.5\n", kSpectrum,
                 "bad.csv:2:2: 'inf' is not a finite number"},
        BadInput{"RaggedRow", "wavelength_nm,a,b\n400,0.5,0.5\n410,0.5\n", kSpectrum,
                 "bad.csv:3:1: 2 cells; expected 3"},
        BadInput{"EmptyFile", "", kSpectrum, "bad.csv:1:1: empty file"},
        BadInput{"SingleSample", "wavelength_nm,a\n550,0.5\n", kSpectrum,
                 "expected at least two wavelengths"},
        BadInput{"ObserverTableWithOneColumn",
                 "wavelength_nm,a\n400,1\n500,1\n",
                 {"spectrum", "{csv}", "--observer", "{csv}"},
                 "an observer table needs three"},
        BadInput{"HugeWavelength", "wavelength_nm,a\n400,0.5\n1e20,0.5\n", kSpectrum,
                 "bad.csv:3:1: wavelength 1e20 nm; expected a wavelength in nm"},
        BadInput{"OverflowingValues", "wavelength_nm,a\n400,1e308\n500,1e308\n600,1e308\n",
                 kSpectrum, "values too large"},
        BadInput{"IlluminantWithoutPower",
                 "wavelength_nm,a\n400,0\n500,0\n",
                 {"spectrum", "{csv}", "--illuminant", "{csv}"},
                 "bad.csv' has no luminous power"},
        BadInput{"NameEndingInK",
                 "wavelength_nm,a\n400,1\n500,1\n",
                 {"spectrum", "{csv}", "--illuminant", "black"},
                 "unknown illuminant 'black'"},
        BadInput{"WhiteOutsideTheLocus",
                 "",
                 {"describe", "0.3,0.3", "--white", "0.7,0.2"},
                 "outside the spectral locus"},
        BadInput{"UnknownSpace",
                 "",
                 {"convert", "srgb", "labx", "1", "1", "1"},
                 "TO: unknown colour space 'labx'"},
        BadInput{"WrongValueCount",
                 "",
                 {"convert", "srgb", "lab", "1", "1"},
                 "2 values given; srgb takes 3"},
        BadInput{"HLGDisplayPeakNotPositive",
                 "",
                 {"convert", "rec2100-hlg:0", "xyz", "1", "1", "1"},
                 "FROM: colour space 'rec2100-hlg:0': HLG display peak"},
        BadInput{"ValueNotANumber",
                 "",
                 {"convert", "srgb", "lab", "1", "x", "1"},
                 "'x' is not a number"},
        BadInput{"ValueNaN", "", {"convert", "srgb", "lab", "1", "nan", "1"}, "not finite"},
        BadInput{"MalformedHex", "", {"convert", "hex", "srgb", "#ff88"}, "expected #rrggbb"},
        BadInput{"MalformedCustomSpace",
                 "",
                 {"convert", "rgb:0.6,0.3,0.3", "xyz", "1", "1", "1"},
                 "expected rgb:"},
        BadInput{"CollinearPrimaries",
                 "",
                 {"convert", "rgb:0.2,0.2,0.4,0.4,0.6,0.6,D65", "xyz", "1", "1", "1"},
                 "collinear"},
        BadInput{"UnknownAdaptation",
                 "",
                 {"convert", "srgb", "lab", "1", "1", "1", "--adapt", "magic"},
                 "unknown chromatic adaptation"},
        BadInput{"UnknownBlackGeneration",
                 "",
                 {"convert", "srgb", "cmyk", "1", "1", "1", "--cmyk", "full"},
                 "--cmyk"},
        BadInput{"InkLimitOutOfRange",
                 "",
                 {"convert", "srgb", "cmyk", "1", "1", "1", "--ink-limit", "500"},
                 "ink"},
        BadInput{
            "MatrixOfNonLinearSpace", "", {"matrix", "lab", "srgb"}, "a 3x3 matrix exists between"},
        BadInput{"UnknownDeltaEMethod",
                 "",
                 {"delta-e", "50,0,0", "50,0,0", "--method", "99"},
                 "--method"},
        BadInput{"DeltaEWrongCount", "", {"delta-e", "50,0", "50,0,0"}, "C1"},
        BadInput{"HeaderOnly", "wavelength_nm,a\n", kSpectrum, "no data rows"},
        BadInput{"NoOverlap", "wavelength_nm,a\n900,0.5\n910,0.5\n", kSpectrum,
                 "does not overlap the summation range 360–830 nm"},
        BadInput{"EmissionNotPositive",
                 "wavelength_nm,a\n400,-0.5\n500,-0.5\n",
                 {"spectrum", "{csv}", "--emissive"},
                 "no positive luminous total"},
        BadInput{"MissingFile",
                 "",
                 {"spectrum", "/nonexistent/spectrum.csv"},
                 "/nonexistent/spectrum.csv: cannot open"},
        BadInput{"UnknownIlluminant",
                 "wavelength_nm,a\n400,1\n500,1\n",
                 {"spectrum", "{csv}", "--illuminant", "D66"},
                 "unknown illuminant 'D66'"},
        BadInput{"UnknownObserver",
                 "wavelength_nm,a\n400,1\n500,1\n",
                 {"spectrum", "{csv}", "--observer", "1970"},
                 "unknown observer '1970'"},
        BadInput{"DaylightOutOfRange",
                 "wavelength_nm,a\n400,1\n500,1\n",
                 {"spectrum", "{csv}", "--illuminant", "daylight:2000"},
                 "outside the CIE daylight range"},
        BadInput{"UnitsWithoutEmissive",
                 "wavelength_nm,a\n400,1\n500,1\n",
                 {"spectrum", "{csv}", "--units", "W/nm"},
                 "add --emissive"},
        BadInput{"UnknownUnits",
                 "wavelength_nm,a\n400,1\n500,1\n",
                 {"spectrum", "{csv}", "--emissive", "--units", "W"},
                 "--units 'W'"},
        BadInput{"MalformedXy", "", {"describe", "0.3,abc"}, "'abc' is not a number"},
        BadInput{"ThreeNumbersForXy", "", {"describe", "0.3,0.3,0.3"}, "expected 2"},
        BadInput{"SingleNumber", "", {"describe", "0.3"}, "expected x,y"},
        BadInput{"XyOutsideDiagram", "", {"describe", "0.9,0.9"}, "is not a chromaticity"},
        BadInput{"XyNaN", "", {"describe", "nan,0.3"}, "is not finite"},
        BadInput{"NegativeXYZ", "", {"describe", "xyz:-1,1,1"}, "non-negative"},
        BadInput{"UnknownColour", "", {"describe", "mauve"}, "unknown illuminant 'mauve'"},
        BadInput{"BadWhite", "", {"describe", "0.3,0.3", "--white", "0.3"}, "--white"},
        BadInput{"BadTemperature", "", {"describe", "-5K"}, "not a temperature"},
        BadInput{"UnknownCommand", "", {"frobnicate"}, "frobnicate"},
        BadInput{"MissingArgument", "", {"spectrum"}, "file is required"},
        BadInput{"PrecisionOutOfRange",
                 "",
                 {"describe", "0.3,0.3", "--precision", "40"},
                 "--precision"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

// colourconv gamut: blank-line separated blocks of `KEY v1 v2 …` lines.
std::vector<std::vector<std::pair<std::string, std::vector<std::string>>>> plain_blocks(
    const std::string& text) {
  std::vector<std::vector<std::pair<std::string, std::vector<std::string>>>> blocks(1);
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty()) {
      blocks.emplace_back();
      continue;
    }
    std::istringstream words(line);
    std::string key, w;
    words >> key;
    std::vector<std::string> values;
    while (words >> w) values.push_back(w);
    blocks.back().emplace_back(key, values);
  }
  return blocks;
}

double number_of(const std::string& s) {
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  EXPECT_EQ(used, s.size()) << s;
  return v;
}

TEST_F(Cli, GamutPrintsABlockPerSpaceAndPerOrderedPair) {
  const Outcome r = run({"gamut", "srgb", "display-p3", "rec2020"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto blocks = plain_blocks(r.out);
  ASSERT_EQ(blocks.size(), 3u + 6u);  // three spaces, 3 × 2 ordered pairs
  const std::vector<std::string> space_keys = {
      "space",          "primaries_xy", "white_xy",     "primaries_uv_prime",
      "white_uv_prime", "area_xy",      "area_uv_prime"};
  const std::vector<std::string> pair_keys = {"space",
                                              "reference",
                                              "coverage_xy_percent",
                                              "coverage_uv_prime_percent",
                                              "area_ratio_xy_percent",
                                              "area_ratio_uv_prime_percent"};
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> pairs;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    std::vector<std::string> keys;
    std::map<std::string, std::vector<std::string>> v;
    for (const auto& [key, values] : blocks[b]) keys.push_back(key), v[key] = values;
    if (b < 3) {
      EXPECT_EQ(keys, space_keys) << b;
      EXPECT_EQ(v["primaries_xy"].size(), 6u);
      EXPECT_EQ(v["primaries_uv_prime"].size(), 6u);
      EXPECT_EQ(v["white_xy"], (std::vector<std::string>{"0.312700", "0.329000"}));
      for (const char* k : {"primaries_xy", "primaries_uv_prime", "area_xy", "area_uv_prime"})
        for (const std::string& n : v[k]) number_of(n);
      continue;
    }
    EXPECT_EQ(keys, pair_keys) << b;
    auto& numbers = pairs[{v["space"].at(0), v["reference"].at(0)}];
    for (std::size_t k = 2; k < pair_keys.size(); ++k)
      numbers[pair_keys[k]] = number_of(v[pair_keys[k]].at(0));
    // The coverage of B by A never exceeds the ratio of A's area to B's.
    EXPECT_LE(numbers["coverage_xy_percent"], numbers["area_ratio_xy_percent"] + 1e-6);
    EXPECT_LE(numbers["coverage_uv_prime_percent"], numbers["area_ratio_uv_prime_percent"] + 1e-6);
  }
  EXPECT_EQ(pairs.size(), 6u);
  // sRGB: R (0.64, 0.33), G (0.30, 0.60), B (0.15, 0.06); by hand the shoelace area is 0.11205.
  EXPECT_EQ(blocks[0][0].second, std::vector<std::string>{"srgb"});
  EXPECT_EQ(blocks[0][5].second, std::vector<std::string>{"0.112050"});
  EXPECT_EQ(blocks[0][1].second, (std::vector<std::string>{"0.640000", "0.330000", "0.300000",
                                                           "0.600000", "0.150000", "0.060000"}));
  // Rec.2020 and P3 cover all of sRGB.
  EXPECT_EQ((pairs[{"rec2020", "srgb"}]["coverage_xy_percent"]), 100);
  EXPECT_EQ((pairs[{"rec2020", "srgb"}]["coverage_uv_prime_percent"]), 100);
  EXPECT_EQ((pairs[{"display-p3", "srgb"}]["coverage_xy_percent"]), 100);
  EXPECT_GT((pairs[{"display-p3", "srgb"}]["area_ratio_xy_percent"]), 100);
}

TEST_F(Cli, GamutJsonIsOneObjectPerBlock) {
  const Outcome r = run({"gamut", "srgb", "display-p3", "rec2020", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int spaces = 0, pairs = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j.contains("reference")) {
      ++pairs;
      EXPECT_LE(j["coverage_xy_percent"].get<double>(),
                j["area_ratio_xy_percent"].get<double>() + 1e-6);
      EXPECT_GE(j["coverage_uv_prime_percent"].get<double>(), 0);
    } else {
      ++spaces;
      EXPECT_EQ(j["primaries_xy"].size(), 3u);
      EXPECT_EQ(j["primaries_xy"][0].size(), 2u);
      EXPECT_EQ(j["white_uv_prime"].size(), 2u);
      EXPECT_GT(j["area_uv_prime"].get<double>(), 0);
    }
  }
  EXPECT_EQ(spaces, 3);
  EXPECT_EQ(pairs, 6);
  const auto first = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
  EXPECT_EQ(first["space"], "srgb");
  EXPECT_EQ(first["area_xy"].get<double>(), 0.11205);  // by hand, rounded to 6 decimals
  EXPECT_EQ(first["white_xy"], (nlohmann::json{0.3127, 0.329}));
}

TEST_F(Cli, GamutOfOneSpaceIsItsBlockAlone) {
  const Outcome r = run({"gamut", "ntsc1953"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(plain_blocks(r.out).size(), 1u);
  // NTSC 1953: C white (0.31006, 0.31616).
  EXPECT_EQ(parse_plain(r.out).at("white_xy"), (std::vector<std::string>{"0.310060", "0.316160"}));
  const Outcome help = run({"gamut", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("coverage_xy_percent"), std::string::npos);
  EXPECT_NE(help.out.find("area_ratio_uv_prime_percent"), std::string::npos);
}

TEST_F(Cli, ConvertWithGamutMapPrintsAnInGamutValue) {
  // Without a mapping Rec.2020's green is printed as it is: negative red in sRGB.
  const Outcome unmapped = run({"convert", "rec2020", "srgb", "0", "1", "0"});
  ASSERT_EQ(unmapped.status, 0) << unmapped.err;
  EXPECT_EQ(unmapped.out.front(), '-');
  for (const char* method : {"chroma", "clip", "white"}) {
    const Outcome r = run({"convert", "rec2020", "srgb", "0", "1", "0", "--gamut-map", method});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream words(r.out);
    std::string w;
    int count = 0;
    while (words >> w) {
      const double v = number_of(w);
      EXPECT_GE(v, 0) << method;
      EXPECT_LE(v, 1) << method;
      ++count;
    }
    EXPECT_EQ(count, 3);
    const Outcome j =
        run({"convert", "rec2020", "srgb", "0", "1", "0", "--gamut-map", method, "--json"});
    ASSERT_EQ(j.status, 0) << j.err;
    const auto json = nlohmann::json::parse(j.out);
    EXPECT_FALSE(json["out_of_gamut"].get<bool>()) << method;
    EXPECT_TRUE(json["gamut_mapped"].get<bool>()) << method;
  }
  // The chroma-mapped green stays green: red 0, green the largest.
  const Outcome c = run({"convert", "rec2020", "srgb", "0", "1", "0", "--gamut-map", "chroma"});
  std::istringstream words(c.out);
  double rgb[3];
  for (double& v : rgb) words >> v;
  EXPECT_GT(rgb[1], rgb[0]);
  EXPECT_GT(rgb[1], rgb[2]);
}

TEST_F(Cli, GamutMapLeavesInGamutColoursAndWorksForEveryRGBBasedTarget) {
  const Outcome plain = run({"convert", "srgb", "display-p3", "0.2", "0.4", "0.6", "--json"});
  for (const char* method : {"chroma", "clip", "white"}) {
    const Outcome r = run(
        {"convert", "srgb", "display-p3", "0.2", "0.4", "0.6", "--gamut-map", method, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["gamut_mapped"].get<bool>());
    j.erase("gamut_mapped");
    EXPECT_EQ(j, nlohmann::json::parse(plain.out)) << method;
  }
  for (const char* to : {"hsv", "hls", "cmy", "cmyk", "hex", "srgb-linear", "rec709"}) {
    const Outcome r =
        run({"convert", "rec2020", to, "0", "1", "0", "--gamut-map", "chroma", "--json"});
    ASSERT_EQ(r.status, 0) << to << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["out_of_gamut"].get<bool>()) << to;
    EXPECT_TRUE(j["gamut_mapped"].get<bool>()) << to;
  }
  // Without --gamut-map the JSON has no gamut_mapped key.
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("gamut_mapped"));
}

TEST_F(Cli, ListNamesTheGamutMappings) {
  const auto v = parse_plain(run({"list"}).out);
  EXPECT_EQ(v.at("gamut_mappings"), (std::vector<std::string>{"clip", "white", "chroma"}));
}

INSTANTIATE_TEST_SUITE_P(
    GamutErrors, CliBadInput,
    ::testing::Values(
        BadInput{"UnknownGamutMapping",
                 "",
                 {"convert", "rec2020", "srgb", "0", "1", "0", "--gamut-map", "perceptual"},
                 "--gamut-map: unknown gamut mapping 'perceptual': expected clip, white or chroma"},
        BadInput{"GamutMapToLab",
                 "",
                 {"convert", "rec2020", "lab", "0", "1", "0", "--gamut-map", "chroma"},
                 "lab has no gamut to map into"},
        BadInput{"GamutMapToOKLCh",
                 "",
                 {"convert", "srgb", "oklch", "1", "1", "1", "--gamut-map", "clip"},
                 "oklch has no gamut to map into"},
        BadInput{"GamutUnknownSpace", "", {"gamut", "srgb", "labx"}, "SPACE 2: unknown RGB space"},
        BadInput{"GamutOfANonRGBSpace", "", {"gamut", "lab"}, "SPACE 1: unknown RGB space 'lab'"},
        BadInput{"GamutCollinearPrimaries",
                 "",
                 {"gamut", "rgb:0.2,0.2,0.4,0.4,0.6,0.6,D65"},
                 "collinear"},
        BadInput{"GamutWithoutSpaces", "", {"gamut"}, "spaces is required"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

}  // namespace
