// colourconv composite, run as a user runs it: PNGs in (made from raw RGBA
// bytes with colourconv image), a PNG out read back as raw bytes, the
// report, offsets, operators, opacity, a colour, linear light, and bad input
// leaving nothing behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli/cli_fixture.hpp"

namespace {

using namespace cli_test;
namespace fs = std::filesystem;

struct Px {
  unsigned char r, g, b, a;
  friend bool operator==(const Px&, const Px&) = default;
};

std::ostream& operator<<(std::ostream& os, const Px& p) {
  return os << '(' << int{p.r} << ", " << int{p.g} << ", " << int{p.b} << ", " << int{p.a} << ')';
}

class Composite : public Cli {
 protected:
  // A w×h RGBA8888 PNG of one colour.
  fs::path png(const std::string& name, int w, int h, Px p) {
    std::string bytes;
    for (int i = 0; i < w * h; ++i)
      bytes += {static_cast<char>(p.r), static_cast<char>(p.g), static_cast<char>(p.b),
                static_cast<char>(p.a)};
    const fs::path raw = write(name + ".raw", bytes);
    const fs::path out = dir_ / (name + ".png");
    const Outcome r =
        run({"image", raw.string(), out.string(), "--raw", "--width", std::to_string(w), "--height",
             std::to_string(h), "--in-format", "RGBA8888"});
    EXPECT_EQ(r.status, 0) << r.err;
    fs::remove(raw);
    return out;
  }
  // The pixels of a PNG, row by row, as RGBA bytes.
  std::vector<Px> pixels(const fs::path& file) {
    const fs::path raw = dir_ / "read-back.raw";
    const Outcome r = run({"image", file.string(), raw.string()});
    EXPECT_EQ(r.status, 0) << r.err;
    const std::string bytes = read_file(raw);
    fs::remove(raw);
    std::vector<Px> out;
    for (std::size_t i = 0; i + 4 <= bytes.size(); i += 4)
      out.push_back({static_cast<unsigned char>(bytes[i]), static_cast<unsigned char>(bytes[i + 1]),
                     static_cast<unsigned char>(bytes[i + 2]),
                     static_cast<unsigned char>(bytes[i + 3])});
    return out;
  }
};

const Px kBlue{0, 0, 255, 255}, kHalfRed{255, 0, 0, 128};
// Half-covered red over opaque blue: red pre-multiplied is 128/255 of red;
// over blue: (128, 0, 255·127/255 = 127, 255) — exact, so the float working
// form of a straight PNG and 8-bit pre-multiplied arithmetic agree.
const Px kRedOverBlue{128, 0, 127, 255};

TEST_F(Composite, SrcOverInsideTheForegroundOnly) {
  const fs::path fg = png("fg", 2, 2, kHalfRed), bg = png("bg", 4, 3, kBlue);
  const fs::path out = dir_ / "out.png";
  const Outcome r =
      run({"composite", fg.string(), bg.string(), out.string(), "--offset", "1,1", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json(r);
  EXPECT_EQ(j["op"], "src-over");
  EXPECT_EQ(j["overlap"], nlohmann::json::array({1, 1, 2, 2}));
  EXPECT_EQ(j["out_format"], "RGBA8888");
  EXPECT_EQ(j["domain"], "encoded");
  const std::vector<Px> p = pixels(out);
  ASSERT_EQ(p.size(), 12u);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(p[y * 4 + x], (x >= 1 && x <= 2 && y >= 1) ? kRedOverBlue : kBlue) << x << "," << y;
}

TEST_F(Composite, OffsetsNegativeAndOutside) {
  const fs::path fg = png("fg", 2, 2, kHalfRed), bg = png("bg", 3, 3, kBlue);
  const fs::path out = dir_ / "out.png";
  Outcome r =
      run({"composite", fg.string(), bg.string(), out.string(), "--offset", "-1,-1", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["overlap"], nlohmann::json::array({0, 0, 1, 1}));
  std::vector<Px> p = pixels(out);
  ASSERT_EQ(p.size(), 9u);
  EXPECT_EQ(p[0], kRedOverBlue);
  EXPECT_EQ(p[1], kBlue);
  // No overlap is not an error: the output is BG.
  for (const char* offset : {"3,0", "-2,0", "0,10", "-100,-100"}) {
    r = run({"composite", fg.string(), bg.string(), out.string(), "--offset", offset, "--json"});
    ASSERT_EQ(r.status, 0) << offset << ": " << r.err;
    EXPECT_TRUE(json(r)["overlap"].is_null());
    EXPECT_EQ(json(r)["path"], "none");
    EXPECT_EQ(pixels(out), std::vector<Px>(9, kBlue)) << offset;
  }
}

TEST_F(Composite, OperatorsOpacityAndAliases) {
  const fs::path fg = png("fg", 2, 1, kHalfRed), bg = png("bg", 3, 1, kBlue);
  const fs::path out = dir_ / "out.png";
  // clear acts inside FG's rectangle only.
  ASSERT_EQ(run({"composite", fg.string(), bg.string(), out.string(), "--op", "clear"}).status, 0);
  EXPECT_EQ(pixels(out), (std::vector<Px>{{0, 0, 0, 0}, {0, 0, 0, 0}, kBlue}));
  // over is src-over; ImageMagick's spelling is accepted too.
  for (const char* name : {"over", "SrcOver"}) {
    ASSERT_EQ(run({"composite", fg.string(), bg.string(), out.string(), "--op", name}).status, 0);
    EXPECT_EQ(pixels(out), (std::vector<Px>{kRedOverBlue, kRedOverBlue, kBlue})) << name;
  }
  // dst-over: blue is opaque, so it stays.
  ASSERT_EQ(run({"composite", fg.string(), bg.string(), out.string(), "--op", "dst-over"}).status,
            0);
  EXPECT_EQ(pixels(out), std::vector<Px>(3, kBlue));
  // Opaque red at opacity 0.5: (0.5, 0, 0, 0.5) over blue is (0.5, 0, 0.5, 1),
  // codes 128 (halves up).
  const fs::path red = png("red", 1, 1, {255, 0, 0, 255});
  ASSERT_EQ(run({"composite", red.string(), bg.string(), out.string(), "--opacity", "0.5"}).status,
            0);
  EXPECT_EQ(pixels(out), (std::vector<Px>{{128, 0, 128, 255}, kBlue, kBlue}));
}

TEST_F(Composite, ColourOverTheWholeImage) {
  const fs::path bg = png("bg", 2, 2, kBlue);
  const fs::path out = dir_ / "out.png";
  // α 0x80 is 128/255: the half-covered red; 0.5 exactly leaves blue 127.5,
  // code 128 (halves up).
  for (const auto& [colour, want] :
       std::vector<std::pair<const char*, Px>>{{"#ff000080", kRedOverBlue},
                                               {"ff000080", kRedOverBlue},
                                               {"1,0,0,0.5", {128, 0, 128, 255}}}) {
    const Outcome r = run({"composite", bg.string(), out.string(), "--colour", colour, "--json"});
    ASSERT_EQ(r.status, 0) << colour << ": " << r.err;
    EXPECT_EQ(json(r)["overlap"], nlohmann::json::array({0, 0, 2, 2}));
    EXPECT_EQ(pixels(out), std::vector<Px>(4, want)) << colour;
  }
  // R,G,B alone is opaque.
  ASSERT_EQ(run({"composite", bg.string(), out.string(), "--color", "0,1,0"}).status, 0);
  EXPECT_EQ(pixels(out), std::vector<Px>(4, (Px{0, 255, 0, 255})));
}

// White at α = 128/255 over black in sRGB: encoded 128; in linear light the
// mix is 128/255 = 0.50196, encoded by sRGB (1.055·L^(1/2.4) − 0.055) to
// 0.7367 → code 188.
TEST_F(Composite, LinearLightAgainstEncodedValues) {
  const fs::path fg = png("fg", 1, 1, {255, 255, 255, 128}), bg = png("bg", 1, 1, {0, 0, 0, 255});
  const fs::path out = dir_ / "out.png";
  ASSERT_EQ(run({"composite", fg.string(), bg.string(), out.string(), "--encoded"}).status, 0);
  EXPECT_EQ(pixels(out), (std::vector<Px>{{128, 128, 128, 255}}));
  const Outcome r =
      run({"composite", fg.string(), bg.string(), out.string(), "--linear", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["domain"], "linear");
  EXPECT_EQ(pixels(out), (std::vector<Px>{{188, 188, 188, 255}}));
}

TEST_F(Composite, HelpExplainsTheOptionsAndListsTheOperators) {
  const Outcome r = run({"composite", "--help"});
  ASSERT_EQ(r.status, 0);
  for (const char* word :
       {"--op",    "--offset", "--opacity", "--linear", "--encoded", "--colour", "clear",
        "src",     "dst",      "src-over",  "dst-over", "src-in",    "dst-in",   "src-out",
        "dst-out", "src-atop", "dst-atop",  "xor",      "plus",      "over",     "A atop B"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  const Outcome list = run({"list", "--json"});
  ASSERT_EQ(list.status, 0);
  EXPECT_EQ(json(list)["composite_operators"].size(), 14u);
}

// One line on stderr, exit 2, no output file (and no temporary) left.
TEST_F(Composite, BadInputIsOneLineAndLeavesNothing) {
  const fs::path fg = png("fg", 2, 2, kHalfRed), bg = png("bg", 3, 3, kBlue);
  const fs::path not_png = write("text.png", "this is not a PNG");
  // A foreground cut short where its rows fall below the background: the
  // rows the composite uses are whole, and the file is refused all the same.
  const fs::path tall = png("tall", 3, 200, kHalfRed);
  const std::string tall_bytes = read_file(tall);
  const fs::path cut = write("cut.png", tall_bytes.substr(0, tall_bytes.size() * 3 / 4));
  const std::string out = (dir_ / "x.png").string();
  const std::vector<std::vector<std::string>> cases = {
      {"composite", cut.string(), bg.string(), out},
      {"composite", fg.string(), bg.string(), out, "--op", "multiply"},
      {"composite", bg.string(), out, "--colour", "#ff0000", "--offset", "1,1"},
      {"composite", fg.string(), bg.string(), out, "--offset", "1"},
      {"composite", fg.string(), bg.string(), out, "--offset", "a,b"},
      {"composite", fg.string(), bg.string(), out, "--offset", "1,2,3"},
      {"composite", fg.string(), bg.string(), out, "--offset", "1.5,2"},
      {"composite", fg.string(), bg.string(), out, "--opacity", "1.5"},
      {"composite", fg.string(), bg.string(), out, "--opacity", "-0.1"},
      {"composite", fg.string(), bg.string(), out, "--opacity", "nan"},
      {"composite", fg.string(), bg.string(), out, "--opacity", "half"},
      {"composite", fg.string(), bg.string(), out, "--linear", "--encoded"},
      {"composite", (dir_ / "missing.png").string(), bg.string(), out},
      {"composite", not_png.string(), bg.string(), out},
      {"composite", fg.string(), bg.string()},
      {"composite", fg.string(), bg.string(), (dir_ / "x.unknown").string()},
      {"composite", fg.string(), bg.string(), (dir_ / "x.jpg").string()},  // alpha into JPEG
      {"composite", bg.string(), out, "--colour", "#12345"},
      {"composite", bg.string(), out, "--colour", "1,0,2"},
      {"composite", fg.string(), bg.string(), out, "--colour", "#ff0000"},
  };
  for (const auto& args : cases) {
    const Outcome r = run(args);
    std::string joined;
    for (const auto& a : args) joined += a + ' ';
    EXPECT_EQ(r.status, 2) << joined << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << joined;
  }
  for (const std::string& name : files())
    EXPECT_TRUE(name == "fg.png" || name == "bg.png" || name == "text.png" || name == "tall.png" ||
                name == "cut.png" || name == "stdin.txt" || name == "out" || name == "err")
        << "left behind: " << name;
}

}  // namespace

namespace {

// Where the file stores another format than the background's (OpenEXR holds
// RGBA8888 as pre-multiplied half floats), each composited strip is
// converted to it on the way out: the same pixels as compositing to PNG and
// converting that file, and the report names both formats.
TEST_F(Composite, IntoAFileOfAnotherFormatTheStripsAreConverted) {
  const fs::path fg = png("fg", 5, 70, kHalfRed), bg = png("bg", 9, 150, kBlue);
  const fs::path direct = dir_ / "direct.exr", via_png = dir_ / "via.png",
                 via_exr = dir_ / "via.exr";
  const Outcome r =
      run({"composite", fg.string(), bg.string(), direct.string(), "--offset", "2,40", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["out_format"], "RGBA8888");
  EXPECT_EQ(json(r)["stored_as"], "RGBA16F_PRE");
  ASSERT_EQ(
      run({"composite", fg.string(), bg.string(), via_png.string(), "--offset", "2,40"}).status, 0);
  ASSERT_EQ(run({"image", via_png.string(), via_exr.string()}).status, 0);
  const fs::path a = dir_ / "a.raw", b = dir_ / "b.raw";
  ASSERT_EQ(run({"image", direct.string(), a.string()}).status, 0);
  ASSERT_EQ(run({"image", via_exr.string(), b.string()}).status, 0);
  const std::string pixels = read_file(a);
  EXPECT_EQ(pixels.size(), 9u * 150 * 8);  // four half floats a pixel
  EXPECT_EQ(pixels, read_file(b));
}

}  // namespace
