// colourconv image --dither, run as a user runs it: each target (1-bit grey,
// levels, a palette, a packed format, CMYK plates) and the bad input that
// must leave nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_fixture.hpp"

namespace {

using namespace cli_test;
namespace fs = std::filesystem;

class Dither : public Cli {
 protected:
  // A 40×20 RGB888 PPM: a horizontal grey ramp over a colour ramp.
  fs::path ppm() {
    std::string data = "P6\n40 20\n255\n";
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 40; ++x) {
        const char v = static_cast<char>(x * 255 / 39);
        data += v;
        data += y < 10 ? v : static_cast<char>(255 - x * 6);
        data += y < 10 ? v : static_cast<char>(y * 12);
      }
    return write("in.ppm", data);
  }
  // The --json report of dithering the ramp by `method` with `extra`
  // options (null when the run failed, which is reported).
  nlohmann::json dithered(const std::string& method, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"image",    ppm().string(), (dir_ / "d.png").string(),
                                     "--dither", method,         "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? json(r) : nlohmann::json{};
  }
  std::set<unsigned char> bytes_of(const fs::path& p) {
    const std::string s = read_file(p);
    return {s.begin(), s.end()};
  }
};

TEST_F(Dither, DefaultsToOneBitGreyAndReportsItsQuality) {
  const Outcome r = run({"image", ppm().string(), (dir_ / "out.png").string(), "--dither",
                         "floyd-steinberg", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json(r);
  EXPECT_EQ(j["out_format"], "GREY1");
  EXPECT_EQ(j["dither"], "floyd-steinberg");
  EXPECT_EQ(j["dither_domain"], "linear");
  EXPECT_EQ(j["dither_quality_sigma_px"], 1.0);
  EXPECT_GT(j["dither_mean_delta_e_2000"].get<double>(), 0.0);
  const Outcome back = run({"image", (dir_ / "out.png").string(), "--describe", "--json"});
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_EQ(json(back)["format"], "GREY1");  // a 1-bit PNG
}

TEST_F(Dither, LevelsPerChannelWriteOnlyThoseLevels) {
  for (const char* method : {"bayer4", "atkinson", "blue-noise", "sierra-lite"}) {
    const fs::path out = dir_ / (std::string(method) + ".raw");
    const Outcome r = run({"image", ppm().string(), out.string(), "--dither", method, "--levels",
                           "4", "--format", "RGB888"});
    ASSERT_EQ(r.status, 2) << method << ": --levels and --format are one choice: " << r.err;
    const Outcome ok =
        run({"image", ppm().string(), out.string(), "--dither", method, "--levels", "4"});
    ASSERT_EQ(ok.status, 0) << method << ": " << ok.err;
    EXPECT_EQ(fs::file_size(out), 40u * 20 * 3);
    const std::set<unsigned char> levels = {0, 85, 170, 255};  // round(k·255/3)
    for (unsigned char b : bytes_of(out)) EXPECT_TRUE(levels.count(b)) << method << ": " << int(b);
  }
}

// Two levels a channel make 8 colours: into a PNG they go as a 4-bit
// indexed image of exactly those colours, with the same pixels as the RGB
// dump (read back), and the report names the format stored.
TEST_F(Dither, FewLevelsPerChannelAreWrittenAsAnIndexedPng) {
  const fs::path png = dir_ / "l.png", raw = dir_ / "l.raw";
  const Outcome r =
      run({"image", ppm().string(), png.string(), "--dither", "bayer8", "--levels", "2", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["out_format"], "INDEXED4");
  EXPECT_EQ(json(r)["out_palette"], 8);
  ASSERT_EQ(
      run({"image", ppm().string(), raw.string(), "--dither", "bayer8", "--levels", "2"}).status,
      0);
  const fs::path back = dir_ / "back.raw";
  ASSERT_EQ(run({"image", png.string(), back.string(), "--format", "RGB888"}).status, 0);
  EXPECT_EQ(read_file(back), read_file(raw));
}

TEST_F(Dither, ToAPaletteEmitsOnlyItsEntries) {
  const fs::path out = dir_ / "idx.raw";
  const Outcome r = run({"image", ppm().string(), out.string(), "--dither", "jarvis-judice-ninke",
                         "--palette", "cga", "--serpentine", "--format", "INDEXED8", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["out_palette"], 16);
  for (unsigned char i : bytes_of(out)) EXPECT_LT(i, 16);
  EXPECT_GT(bytes_of(out).size(), 4u);  // a ramp dithered to CGA uses many of its colours
}

// The palette entry is chosen by gamma-rgb when the error is in linear light
// and by rgb in code values, unless --match names one; the report says which,
// and the choices differ on the ramp.
TEST_F(Dither, MatchDefaultsByDomainAndIsReported) {
  const auto indices = [&](std::vector<std::string> extra, const std::string& expect) {
    const fs::path out = dir_ / ("m" + std::to_string(extra.size()) + expect + ".raw");
    std::vector<std::string> args = {"image",           ppm().string(), out.string(), "--dither",
                                     "floyd-steinberg", "--palette",    "cga",        "--format",
                                     "INDEXED8",        "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(json(r)["dither_match"], expect);
    return read_file(out);
  };
  const auto gamma = indices({}, "gamma-rgb"),
             named = indices({"--match", "gamma-rgb"}, "gamma-rgb");
  const auto rgb = indices({"--match", "rgb"}, "rgb"),
             oklab = indices({"--match", "oklab"}, "oklab");
  EXPECT_EQ(gamma, named);
  EXPECT_NE(gamma, rgb);
  EXPECT_NE(gamma, oklab);
  indices({"--encoded"}, "rgb");
  const Outcome mapping = run({"image", ppm().string(), (dir_ / "x.png").string(), "--palette",
                               "cga", "--match", "gamma-rgb"});
  EXPECT_EQ(mapping.status, 2);
  EXPECT_NE(mapping.err.find("only for --dither"), std::string::npos) << mapping.err;
}

TEST_F(Dither, ToAPackedFormatWhilePacking) {
  const fs::path out = dir_ / "fb.raw";
  const Outcome r = run({"image", ppm().string(), out.string(), "--dither", "floyd-steinberg",
                         "--format", "RGB565", "--amount", "80%", "--encoded", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["out_format"], "RGB565");
  EXPECT_EQ(json(r)["dither_domain"], "encoded");
  EXPECT_EQ(fs::file_size(out), 40u * 20 * 2);
}

TEST_F(Dither, HalftoneAndScreens) {
  const Outcome h = run({"image", ppm().string(), (dir_ / "h.png").string(), "--dither", "halftone",
                         "--halftone", "4", "--json"});
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_EQ(json(h)["out_format"], "GREY1");
  const Outcome s = run({"image", ppm().string(), (dir_ / "s.png").string(), "--dither", "screen",
                         "--screen", "30,50", "--dpi", "300"});
  ASSERT_EQ(s.status, 0) << s.err;
  const Outcome p = run({"image", ppm().string(), (dir_ / "plate.png").string(), "--dither",
                         "screen", "--separations", "--angles", "15,75,0,45", "--json"});
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(json(p)["plates"], 4);
  for (const char* plate : {"plate-C.png", "plate-M.png", "plate-Y.png", "plate-K.png"}) {
    ASSERT_TRUE(fs::exists(dir_ / plate)) << plate;
    const Outcome d = run({"image", (dir_ / plate).string(), "--describe", "--json"});
    ASSERT_EQ(d.status, 0) << d.err;
    EXPECT_EQ(json(d)["format"], "GREY1") << plate;
  }
}

// CMYK plates are all written or none: with the magenta plate's name taken
// by a folder, the command fails and the cyan plate written before it goes.
TEST_F(Dither, SeparationsAreAllOrNothing) {
  const fs::path base = dir_ / "plates.png";
  fs::create_directory(dir_ / "plates-M.png");
  const Outcome r =
      run({"image", ppm().string(), base.string(), "--dither", "screen", "--separations"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const char* plate : {"plates-C.png", "plates-Y.png", "plates-K.png"})
    EXPECT_FALSE(fs::exists(dir_ / plate)) << plate;
}

// Plates from an earlier run survive a run that fails: the new ones are
// renamed into place only once all four are written.
TEST_F(Dither, AFailedSeparationKeepsTheEarlierPlates) {
  const fs::path base = dir_ / "plates.png";
  for (const char* plate : {"plates-C.png", "plates-Y.png", "plates-K.png"})
    write(plate, std::string("earlier ") + plate);
  fs::create_directory(dir_ / "plates-M.png");
  const Outcome r =
      run({"image", ppm().string(), base.string(), "--dither", "screen", "--separations"});
  EXPECT_EQ(r.status, 2);
  for (const char* plate : {"plates-C.png", "plates-Y.png", "plates-K.png"})
    EXPECT_EQ(read_file(dir_ / plate), std::string("earlier ") + plate);
  for (const std::string& name : files()) EXPECT_FALSE(name.ends_with(".tmp")) << name;
}

// --quality-sigma sets the blur of the reported figure (a halftone judged at
// its cell size scores better than at 1 px); out of range is refused.
TEST_F(Dither, QualitySigmaSetsTheBlurOfTheFigure) {
  const auto one = dithered("halftone", {}), four = dithered("halftone", {"--quality-sigma", "4"});
  EXPECT_EQ(one["dither_quality_sigma_px"], 1.0);
  EXPECT_EQ(four["dither_quality_sigma_px"], 4.0);
  EXPECT_LT(four["dither_mean_delta_e_2000"].get<double>(),
            one["dither_mean_delta_e_2000"].get<double>());
  for (const char* bad : {"0", "-1", "nan", "2000"}) {
    const Outcome r = run({"image", ppm().string(), (dir_ / "x.png").string(), "--dither",
                           "halftone", "--json", "--quality-sigma", bad});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_FALSE(fs::exists(dir_ / "x.png")) << bad;
  }
}

// A grey result is judged against the grey of the original whatever names
// the grey target (--format GREY4 here), so that more levels score better.
TEST_F(Dither, GreyFormatsAreJudgedAgainstTheOriginalsGrey) {
  const auto figure = [&](const std::vector<std::string>& extra) {
    return dithered("floyd-steinberg", extra)["dither_mean_delta_e_2000"].get<double>();
  };
  const double one_bit = figure({}), four_bits = figure({"--format", "GREY4"});
  EXPECT_LT(four_bits, one_bit);
  EXPECT_LT(four_bits, 2.0);  // a colour reference would count the lost colour: over 10
}

// An option the method would not read is refused with the methods that
// would, from the library's method table.
TEST_F(Dither, AnOptionForAnotherMethodNamesTheMethodsThatReadIt) {
  const Outcome r = run(
      {"image", ppm().string(), (dir_ / "x.png").string(), "--dither", "bayer8", "--serpentine"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "colourconv: --serpentine goes with --dither floyd-steinberg, jarvis-judice-ninke, "
            "stucki, atkinson, burkes, sierra, sierra-two-row or sierra-lite\n");
}

// One line on stderr, exit 2, no output file left.
TEST_F(Dither, BadInputIsOneLineAndLeavesNothing) {
  const fs::path in = ppm();
  const std::string out = (dir_ / "x.png").string();
  const fs::path empty = write("empty.hex", "");
  const std::vector<std::vector<std::string>> cases = {
      {"image", in.string(), out, "--dither", "no-such-method"},
      {"image", in.string(), out, "--dither", "bayer8", "--levels", "1"},
      {"image", in.string(), out, "--dither", "bayer8", "--levels", "257"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--amount", "120"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--amount", "nan"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--palette", empty.string()},
      {"image", in.string(), out, "--dither", "bayer8", "--halftone", "4"},
      {"image", in.string(), out, "--dither", "screen", "--screen", "45"},
      {"image", in.string(), out, "--dither", "screen", "--screen", "45,200", "--dpi", "300"},
      {"image", in.string(), out, "--dither", "bayer8", "--separations"},
      {"image", in.string(), out, "--dither", "screen", "--separations", "--angles", "1,2,3"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--encoded", "--linear"},
      {"image", in.string(), out, "--levels", "4"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--format", "RGB565"},
      // Options the method or target would not use.
      {"image", in.string(), out, "--dither", "bayer8", "--serpentine"},
      {"image", in.string(), out, "--dither", "bayer8", "--amount", "50"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--screen", "45,60"},
      {"image", in.string(), out, "--dither", "bayer8", "--dpi", "600"},
      {"image", in.string(), out, "--dither", "bayer8", "--seed", "7"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--blue-noise-size", "128"},
      {"image", in.string(), out, "--dither", "floyd-steinberg", "--levels", "4", "--palette",
       "cga"},
      {"image", in.string(), out, "--dither", "screen", "--separations", "--levels", "4"},
      {"image", in.string(), out, "--dither", "screen", "--separations", "--palette", "cga"},
      {"image", in.string(), out, "--dither", "screen", "--separations", "--linear"},
      {"image", in.string(), out, "--seed", "3"},
      {"image", in.string(), out, "--dither", "blue-noise", "--seed", "-1"},
      {"image", in.string(), out, "--dither", "screen", "--screen", "45 60 70"},
      {"image", in.string(), out, "--amount", "50"},
  };
  for (const auto& args : cases) {
    const Outcome r = run(args);
    std::string joined;
    for (std::size_t i = 3; i < args.size(); ++i) joined += args[i] + " ";
    EXPECT_EQ(r.status, 2) << joined;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << joined;
  }
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "in.ppm" || name == "empty.hex" || name == "stdin.txt" || name == "out" ||
                name == "err")
        << "left behind: " << name;
  }
}

}  // namespace
