// colourconv image, run as a user runs it: files in, files out, the report
// parsed, raw dumps, palettes, cycling, and bad input leaving nothing behind.
#include <gtest/gtest.h>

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
  nlohmann::json json(const Outcome& r) { return nlohmann::json::parse(r.out); }
  std::vector<std::string> files() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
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
