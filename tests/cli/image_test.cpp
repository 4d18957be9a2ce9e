// colourconv image, run as a user runs it: files in, files out, the report
// parsed, raw dumps, palettes, cycling, and bad input leaving nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_fixture.hpp"

namespace {

using namespace cli_test;
namespace fs = std::filesystem;

class Image : public Cli {
 protected:
  // A 24×16 RGB888 PPM with a gradient and 4 flat bands (P6 is read by
  // OpenImageIO), written by the test itself.
  fs::path ppm() {
    std::string data = "P6\n24 16\n255\n";
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 24; ++x) {
        data += static_cast<char>(x * 10);
        data += static_cast<char>(y < 8 ? 40 : 200);
        data += static_cast<char>((x / 6) * 60);
      }
    return write("in.ppm", data);
  }
};

TEST_F(Image, DescribesAnInputAlone) {
  const Outcome r = run({"image", ppm().string(), "--describe", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json(r);
  EXPECT_EQ(j["format"], "RGB888");
  EXPECT_EQ(j["size"], nlohmann::json::array({24, 16}));
  EXPECT_EQ(j["stride"], 72);
  EXPECT_EQ(j["bytes"], 24 * 16 * 3);
  EXPECT_TRUE(j["palette"].is_null());
  EXPECT_EQ(j["space"], "srgb");
}

TEST_F(Image, WritesARawDumpWithItsStrideAndReadsItBack) {
  const Outcome w = run({"image", ppm().string(), (dir_ / "fb.raw").string(), "--format", "RGB565",
                         "--stride", "64", "--json"});
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_EQ(json(w)["out_format"], "RGB565");
  EXPECT_EQ(fs::file_size(dir_ / "fb.raw"), 64u * 15 + 48);  // stride·(h−1) + row
  const Outcome r =
      run({"image", (dir_ / "fb.raw").string(), (dir_ / "back.png").string(), "--raw", "--width",
           "24", "--height", "16", "--in-format", "RGB565", "--in-stride", "64", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["out_format"], "RGB888");
  // Pixel (0, 0) was (0, 40, 0): G 40 → 6-bit round(40·63/255) = 10 → replicated
  // back to 8 bits 10 << 2 | 10 >> 4 = 40; pixel (1, 0) R 10 → 5-bit 1 → 8.
  const Outcome d =
      run({"image", (dir_ / "back.png").string(), (dir_ / "p.raw").string(), "--json"});
  ASSERT_EQ(d.status, 0) << d.err;
  const std::string bytes = read_file(dir_ / "p.raw");
  ASSERT_EQ(bytes.size(), 24u * 16 * 3);
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 40);
  EXPECT_EQ(static_cast<unsigned char>(bytes[3]), 8);
}

// Rows stored interleaved come back in display order when read with the same
// scan order; an indexed dump reads with its palette.
TEST_F(Image, ScanOrdersAndIndexedDumpsRoundTrip) {
  const fs::path in = ppm();
  ASSERT_EQ(run({"image", in.string(), (dir_ / "tight.raw").string()}).status, 0);
  ASSERT_EQ(
      run({"image", in.string(), (dir_ / "woven.raw").string(), "--scan", "interleave:2"}).status,
      0);
  const std::string tight = read_file(dir_ / "tight.raw"), woven = read_file(dir_ / "woven.raw");
  ASSERT_EQ(tight.size(), 24u * 16 * 3);
  ASSERT_EQ(woven.size(), tight.size());
  // Stored row 1 is display row 2 (rows 0, 2, 4, … first).
  EXPECT_EQ(woven.substr(72, 72), tight.substr(2 * 72, 72));
  const Outcome back =
      run({"image", (dir_ / "woven.raw").string(), (dir_ / "back.raw").string(), "--raw", "--width",
           "24", "--height", "16", "--in-format", "RGB888", "--in-scan", "interleave:2"});
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_EQ(read_file(dir_ / "back.raw"), tight);

  const Outcome indexed = run({"image", in.string(), (dir_ / "i.raw").string(), "--palette",
                               "vga16", "--format", "INDEXED4"});
  ASSERT_EQ(indexed.status, 0) << indexed.err;
  EXPECT_EQ(fs::file_size(dir_ / "i.raw"), 12u * 16);
  const Outcome no_palette = run({"image", (dir_ / "i.raw").string(), (dir_ / "i.png").string(),
                                  "--width", "24", "--height", "16", "--in-format", "INDEXED4"});
  EXPECT_EQ(no_palette.status, 2);
  EXPECT_NE(no_palette.err.find("--in-palette"), std::string::npos) << no_palette.err;
  const Outcome with_palette =
      run({"image", (dir_ / "i.raw").string(), (dir_ / "i.png").string(), "--width", "24",
           "--height", "16", "--in-format", "INDEXED4", "--in-palette", "vga16", "--json"});
  ASSERT_EQ(with_palette.status, 0) << with_palette.err;
  EXPECT_EQ(json(with_palette)["out_palette"], 16);
}

// Colour to grey: luminance in linear light by default; --luma rec601
// --luma-encoded is video Y' = 0.299 R' + 0.587 G' + 0.114 B' (ITU-T H.273,
// MatrixCoefficients 5/6).
TEST_F(Image, GreyFromColourFollowsTheLumaOptions) {
  const fs::path in = ppm();
  ASSERT_EQ(run({"image", in.string(), (dir_ / "y.raw").string(), "--format", "GREY8", "--luma",
                 "rec601", "--luma-encoded"})
                .status,
            0);
  const std::string y = read_file(dir_ / "y.raw");
  ASSERT_EQ(y.size(), 24u * 16);
  // Pixel (23, 15): R' 230, G' 200, B' 180.
  EXPECT_EQ(static_cast<unsigned char>(y[15 * 24 + 23]),
            static_cast<unsigned char>(0.299 * 230 + 0.587 * 200 + 0.114 * 180 + 0.5));
  EXPECT_EQ(run({"image", in.string(), (dir_ / "z.raw").string(), "--format", "GREY8", "--luma",
                 "rec2100"})
                .status,
            2);
}

TEST_F(Image, QuantisesSavesThePaletteAndReportsQuality) {
  const Outcome r =
      run({"image", ppm().string(), (dir_ / "q.png").string(), "--palette", "8", "--palette-method",
           "median-cut", "--save-palette", (dir_ / "q.gpl").string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json(r);
  EXPECT_EQ(j["out_palette"], 8);
  EXPECT_GE(j["mean_delta_e_2000"].get<double>(), 0);
  EXPECT_GE(j["p95_delta_e_2000"].get<double>(), j["mean_delta_e_2000"].get<double>());
  EXPECT_EQ(read_file(dir_ / "q.gpl").rfind("GIMP Palette", 0), 0u);
  const Outcome back = run({"image", (dir_ / "q.png").string(), "--describe", "--json"});
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_EQ(json(back)["palette"], 8);
  EXPECT_EQ(json(back)["format"], "INDEXED4");  // 8 entries: the smallest PNG depth is 4 bits
}

TEST_F(Image, CyclingWritesNumberedFramesOrOneGif) {
  const Outcome r = run({"image", ppm().string(), (dir_ / "f.png").string(), "--palette", "vga16",
                         "--cycle", "2:5:1", "--frames", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"f-0000.png", "f-0001.png", "f-0002.png"})
    EXPECT_TRUE(fs::exists(dir_ / name)) << name;
  const Outcome g = run({"image", ppm().string(), (dir_ / "f.gif").string(), "--palette", "vga16",
                         "--cycle", "2:5:1", "--frames", "4", "--json"});
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_EQ(json(g)["frames"], 4);
  EXPECT_EQ(read_file(dir_ / "f.gif").substr(0, 6), "GIF89a");
}

TEST_F(Image, ConvertsToAnotherSpaceAndTagsTheFile) {
  const Outcome r =
      run({"image", ppm().string(), (dir_ / "p3.png").string(), "--to", "display-p3", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Outcome back = run({"image", (dir_ / "p3.png").string(), "--describe", "--json"});
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_EQ(json(back)["space"], "display-p3");
}

// The delay of each frame of a GIF, from its Graphic Control Extensions
// (GIF89a: 0x21 0xF9 0x04, packed byte, delay in centiseconds little-endian).
std::vector<int> gif_delays(const std::string& gif) {
  std::vector<int> delays;
  for (std::size_t i = gif.find("\x21\xF9\x04"); i != std::string::npos && i + 6 < gif.size();
       i = gif.find("\x21\xF9\x04", i + 1))
    delays.push_back(static_cast<unsigned char>(gif[i + 4]) | static_cast<unsigned char>(gif[i + 5])
                                                                  << 8);
  return delays;
}

TEST_F(Image, DelaySetsEveryGifFrame) {
  const Outcome r = run({"image", ppm().string(), (dir_ / "d.gif").string(), "--palette", "vga16",
                         "--cycle", "2:5:1", "--frames", "3", "--delay", "7"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(gif_delays(read_file(dir_ / "d.gif")), (std::vector<int>{7, 7, 7}));
  const Outcome d = run({"image", ppm().string(), (dir_ / "e.gif").string(), "--palette", "vga16",
                         "--cycle", "2:5:1", "--frames", "2"});
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(gif_delays(read_file(dir_ / "e.gif")), (std::vector<int>{10, 10}));  // the default
}

// Mapping to a fixed palette measures in the space --match names: the two
// spaces rank the CGA colours differently for some of the gradient's colours.
TEST_F(Image, MatchChoosesThePerceptualSpaceOfThePaletteSearch) {
  const fs::path in = ppm();
  const auto indices = [&](const std::string& match) {
    const fs::path out = dir_ / ("m-" + match + ".raw");
    const Outcome r = run({"image", in.string(), out.string(), "--palette", "cga", "--match", match,
                           "--format", "INDEXED8"});
    EXPECT_EQ(r.status, 0) << r.err;
    return read_file(out);
  };
  const std::string oklab = indices("oklab"), lab = indices("lab"), cielab = indices("cielab");
  ASSERT_EQ(oklab.size(), 24u * 16);
  EXPECT_NE(oklab, lab);
  EXPECT_EQ(lab, cielab);  // two names of one space
  EXPECT_EQ(oklab, read_file([&] {
              const fs::path out = dir_ / "m-default.raw";
              run({"image", in.string(), out.string(), "--palette", "cga", "--format", "INDEXED8"});
              return out;
            }()));  // OKLab is the default
}

TEST_F(Image, JpegQualityTradesSizeForFidelity) {
  const fs::path in = ppm();
  ASSERT_EQ(run({"image", in.string(), (dir_ / "q20.jpg").string(), "--jpeg-quality", "20"}).status,
            0);
  ASSERT_EQ(run({"image", in.string(), (dir_ / "q95.jpg").string(), "--jpeg-quality", "95"}).status,
            0);
  EXPECT_LT(fs::file_size(dir_ / "q20.jpg"), fs::file_size(dir_ / "q95.jpg"));
  const Outcome back = run({"image", (dir_ / "q95.jpg").string(), "--describe", "--json"});
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_EQ(json(back)["format"], "RGB888");
}

// To ProPhoto (D50) from sRGB (D65) the white is adapted by --adapt: the
// methods give different pixels, and white stays white under each.
TEST_F(Image, AdaptChoosesTheChromaticAdaptation) {
  const fs::path in = ppm();
  std::map<std::string, std::string> pixels;
  for (const char* method : {"bradford", "cat02", "von-kries", "xyz-scaling"}) {
    const fs::path out = dir_ / (std::string(method) + ".raw");
    const Outcome r = run({"image", in.string(), out.string(), "--to", "prophoto", "--adapt",
                           method, "--format", "RGB161616"});
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    pixels[method] = read_file(out);
    ASSERT_EQ(pixels[method].size(), 24u * 16 * 6);
  }
  EXPECT_NE(pixels["bradford"], pixels["cat02"]);
  EXPECT_NE(pixels["bradford"], pixels["von-kries"]);
  EXPECT_NE(pixels["bradford"], pixels["xyz-scaling"]);
  const Outcome bad = run(
      {"image", in.string(), (dir_ / "x.png").string(), "--to", "prophoto", "--adapt", "sideways"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("bradford, cat02, von-kries or xyz-scaling"), std::string::npos)
      << bad.err;
}

// A glow pixel (pre-multiplied, α = 0, colour > 0) beside an ordinary one,
// moved to Display P3: cleared by default, its light kept by --keep-emissive.
TEST_F(Image, KeepEmissiveKeepsTheLightOfAlphaZeroPixels) {
  const float pixels[8] = {0.3f, 0.2f, 0.1f, 0.0f, 0.25f, 0.25f, 0.25f, 0.5f};
  const fs::path in =
      write("glow.raw", std::string(reinterpret_cast<const char*>(pixels), sizeof pixels));
  const auto convert = [&](bool keep) {
    const fs::path out = dir_ / (keep ? "kept.raw" : "cleared.raw");
    std::vector<std::string> args = {
        "image", in.string(),   out.string(),  "--raw", "--width",    "2",        "--height",
        "1",     "--in-format", "RGBA32F_PRE", "--to",  "display-p3", "--format", "RGBA32F_PRE"};
    if (keep) args.push_back("--keep-emissive");
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 0) << r.err;
    std::array<float, 8> v{};
    const std::string bytes = read_file(out);
    EXPECT_EQ(bytes.size(), sizeof v);
    std::memcpy(v.data(), bytes.data(), std::min(bytes.size(), sizeof v));
    return v;
  };
  const auto cleared = convert(false), kept = convert(true);
  EXPECT_EQ(cleared[0], 0.0f);
  EXPECT_EQ(cleared[3], 0.0f);
  EXPECT_GT(kept[0], 0.25f);  // sRGB (0.3, 0.2, 0.1) in P3: red stays near 0.29
  EXPECT_EQ(kept[3], 0.0f);
  for (int i = 4; i < 8; ++i) EXPECT_EQ(cleared[i], kept[i]);  // the ordinary pixel: the same
}

// One line on stderr, exit 2, no output file (and no temporary) left.
TEST_F(Image, BadInputIsOneLineAndLeavesNothing) {
  const fs::path in = ppm();
  const std::vector<std::vector<std::string>> cases = {
      {"image", in.string(), (dir_ / "x.png").string(), "--format", "RGB999"},
      {"image", in.string(), (dir_ / "x.png").string(), "--format", "RGB565"},
      {"image", in.string(), (dir_ / "x.png").string(), "--to", "nowhere"},
      {"image", in.string(), (dir_ / "x.png").string(), "--palette", "300"},
      {"image", in.string(), (dir_ / "x.png").string(), "--palette", "no-such-palette"},
      {"image", in.string(), (dir_ / "x.png").string(), "--cycle", "2:5:1"},
      {"image", (dir_ / "missing.png").string(), (dir_ / "x.png").string()},
      {"image", in.string(), (dir_ / "x.raw").string(), "--stride", "10"},
      {"image", in.string(), (dir_ / "x.unknown").string()},
      {"image", in.string(), (dir_ / "x.png").string(), "--palette", "cga", "--match", "xyz"},
      {"image", in.string(), (dir_ / "x.jpg").string(), "--jpeg-quality", "0"},
      {"image", in.string(), (dir_ / "x.jpg").string(), "--jpeg-quality", "101"},
      {"image", in.string(), (dir_ / "x.gif").string(), "--palette", "vga16", "--cycle", "2:5:1",
       "--frames", "2", "--delay", "-1"},
      // Negative sizes are refused, not wrapped round to 2⁶⁴ − 16; no number
      // of frames is 0 or negative.
      {"image", in.string(), (dir_ / "x.png").string(), "--raw", "--width", "-16", "--height", "2",
       "--in-format", "RGB888"},
      {"image", in.string(), (dir_ / "x.raw").string(), "--stride", "-1"},
      {"image", in.string(), (dir_ / "x.png").string(), "--threads", "-2"},
      {"image", in.string(), (dir_ / "x.gif").string(), "--palette", "vga16", "--cycle", "2:5:1",
       "--frames", "0"},
      {"image", in.string(), (dir_ / "x.gif").string(), "--palette", "vga16", "--cycle", "2:5:1",
       "--frames", "-5"},
      // 10¹² frames were accepted, and their palettes built up front.
      {"image", in.string(), (dir_ / "x.gif").string(), "--palette", "vga16", "--cycle", "2:5:1",
       "--frames", "1000000000000"},
      {"image", in.string(), (dir_ / "x.png").string(), "--dither", "bayer8", "--levels", "0"},
      {"image", in.string(), (dir_ / "x.png").string(), "--dither", "halftone", "--halftone", "0"},
  };
  for (const auto& args : cases) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << args[3];
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  const fs::path raw = write("short.raw", std::string(100, 'x'));
  const Outcome t = run({"image", raw.string(), (dir_ / "x.png").string(), "--raw", "--width", "20",
                         "--height", "20", "--in-format", "RGB888"});
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("1200 expected"), std::string::npos) << t.err;
  for (const std::string& name : files())
    EXPECT_TRUE(name == "in.ppm" || name == "short.raw" || name == "stdin.txt" || name == "out" ||
                name == "err")
        << "left behind: " << name;
}

}  // namespace
