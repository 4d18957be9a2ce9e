#include "colourconv/fb/palette_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace colourconv::fb {
namespace {

namespace fs = std::filesystem;

Palette random_palette(std::size_t n, std::uint32_t seed, bool alpha = false) {
  std::mt19937 rng(seed);
  std::vector<Rgba8> e;
  for (std::size_t i = 0; i < n; ++i)
    e.push_back({static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                 static_cast<std::uint8_t>(rng()),
                 alpha ? static_cast<std::uint8_t>(rng()) : std::uint8_t{255}});
  return *Palette::make(std::move(e));
}

std::string error_of(std::string_view text, PaletteFileFormat format, std::string_view source) {
  Result<PaletteFile> r = parse_palette(text, format, source);
  return r ? std::string("no error") : r.error().message;
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("colourconv_palette_files_" + std::to_string(std::random_device{}()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(PaletteFiles, GimpReadsHeaderNameColumnsCommentsAndNames) {
  const std::string text =
      "\xEF\xBB\xBFGIMP Palette\r\n"
      "Name: Ocean waves\r\n"
      "Columns: 4\r\n"
      "# the sea\r\n"
      "\r\n"
      "  0   0   0\tBlack\r\n"
      "  0   0 160\tDeep blue sea\r\n"
      " 40  80 200\r\n";
  Result<PaletteFile> f = parse_palette(text, PaletteFileFormat::GIMP, "ocean.gpl");
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->name, "Ocean waves");
  EXPECT_EQ(f->columns, 4u);
  ASSERT_EQ(f->palette.size(), 3u);
  EXPECT_EQ(f->palette[1], (Rgba8{0, 0, 160, 255}));
  EXPECT_EQ(f->palette[2], (Rgba8{40, 80, 200, 255}));
  EXPECT_EQ(f->entry_names, (std::vector<std::string>{"Black", "Deep blue sea", ""}));
}

TEST(PaletteFiles, JascAndHexRead) {
  Result<PaletteFile> j =
      parse_palette("JASC-PAL\r\n0100\r\n2\r\n0 0 0\r\n255 128 7\r\n", PaletteFileFormat::JASC);
  ASSERT_TRUE(j) << j.error().message;
  EXPECT_EQ(j->palette[1], (Rgba8{255, 128, 7, 255}));
  Result<PaletteFile> h =
      parse_palette("; a comment\nff8800\n#00FF00\n\n#0000ff80\n", PaletteFileFormat::Hex);
  ASSERT_TRUE(h) << h.error().message;
  ASSERT_EQ(h->palette.size(), 3u);
  EXPECT_EQ(h->palette[0], (Rgba8{255, 136, 0, 255}));
  EXPECT_EQ(h->palette[1], (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(h->palette[2], (Rgba8{0, 0, 255, 128}));
}

TEST(PaletteFiles, EachFormatRoundTrips) {
  PaletteFile gimp{random_palette(256, 1), "Random", 16, {}};
  for (std::size_t i = 0; i < 256; ++i)
    gimp.entry_names.push_back(i % 3 ? "colour " + std::to_string(i) : "");
  Result<std::string> text = format_palette(gimp, PaletteFileFormat::GIMP);
  ASSERT_TRUE(text) << text.error().message;
  Result<PaletteFile> back = parse_palette(*text, PaletteFileFormat::GIMP);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->palette, gimp.palette);
  EXPECT_EQ(back->name, gimp.name);
  EXPECT_EQ(back->columns, gimp.columns);
  EXPECT_EQ(back->entry_names, gimp.entry_names);

  for (std::size_t n : {1u, 16u, 256u}) {
    const PaletteFile jasc{random_palette(n, 2), {}, 0, {}};
    text = format_palette(jasc, PaletteFileFormat::JASC);
    ASSERT_TRUE(text);
    back = parse_palette(*text, PaletteFileFormat::JASC);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->palette, jasc.palette);

    const PaletteFile hex{random_palette(n, 3, /*alpha=*/true), {}, 0, {}};
    text = format_palette(hex, PaletteFileFormat::Hex);
    ASSERT_TRUE(text);
    back = parse_palette(*text, PaletteFileFormat::Hex);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->palette, hex.palette);
  }
}

TEST(PaletteFiles, WrittenFormsAreTheUsualOnes) {
  const PaletteFile f{
      *Palette::make({{0, 0, 160, 255}, {255, 255, 255, 255}}), "Sea", 0, {"Blue", ""}};
  EXPECT_EQ(*format_palette(f, PaletteFileFormat::GIMP),
            "GIMP Palette\nName: Sea\n#\n  0   0 160\tBlue\n255 255 255\n");
  EXPECT_EQ(*format_palette(f, PaletteFileFormat::JASC),
            "JASC-PAL\n0100\n2\n0 0 160\n255 255 255\n");
  EXPECT_EQ(*format_palette(f, PaletteFileFormat::Hex), "0000a0\nffffff\n");
  const PaletteFile translucent{*Palette::make({{1, 2, 3, 4}}), {}, 0, {}};
  EXPECT_EQ(*format_palette(translucent, PaletteFileFormat::Hex), "01020304\n");
  Result<std::string> gimp = format_palette(translucent, PaletteFileFormat::GIMP);
  ASSERT_FALSE(gimp);
  EXPECT_EQ(
      gimp.error().message,
      "GIMP palettes hold no alpha: entry 0 has alpha 4 (write a hex list, .hex, to keep it)");
}

TEST(PaletteFiles, ErrorsNameTheFileTheLineAndWhatWasExpected) {
  using F = PaletteFileFormat;
  EXPECT_EQ(error_of("GIMP Palette\n0 0 0\n1 2\n", F::GIMP, "a.gpl"),
            "a.gpl:3: malformed line '1 2' (expected R G B [name], each 0-255)");
  EXPECT_EQ(error_of("GIMP Palette\n0 0 0\n1 2 x3\n", F::GIMP, "a.gpl"),
            "a.gpl:3: malformed line '1 2 x3' (expected R G B [name], each 0-255)");
  EXPECT_EQ(error_of("GIMP Palette\n# c\n10 300 0 Red\n", F::GIMP, "a.gpl"),
            "a.gpl:3: value 300 is above 255 (expected R G B [name], each 0-255)");
  EXPECT_EQ(error_of("GIMP palette\n0 0 0\n", F::GIMP, "a.gpl"),
            "a.gpl:1: expected the header 'GIMP Palette', found 'GIMP palette'");
  EXPECT_EQ(error_of("GIMP Palette\nName: empty\n# nothing\n", F::GIMP, "a.gpl"),
            "a.gpl: no colours (expected at least one R G B line)");
  EXPECT_EQ(error_of("", F::GIMP, "a.gpl"),
            "a.gpl:1: expected the header 'GIMP Palette', found ''");

  EXPECT_EQ(error_of("JASC-PAL\n0100\n3\n0 0 0\n1 1 1\n", F::JASC, "b.pal"),
            "b.pal:3: the header says 3 colours, the file has 2");
  EXPECT_EQ(error_of("JASC-PAL\n0100\n1\n0 0 0\n1 1 1\n", F::JASC, "b.pal"),
            "b.pal:5: more colours than the 1 the header (line 3) says");
  EXPECT_EQ(error_of("JASC-PAL\n0100\n1\n0 0 256\n", F::JASC, "b.pal"),
            "b.pal:4: value 256 is above 255 (expected R G B, each 0-255)");
  EXPECT_EQ(error_of("JASC-PAL\n0100\n1\n0 0 0 0\n", F::JASC, "b.pal"),
            "b.pal:4: malformed line '0 0 0 0' (expected R G B, each 0-255)");
  EXPECT_EQ(error_of("JASC-PAL\n0100\n300\n", F::JASC, "b.pal"),
            "b.pal:3: the header says 300 colours; a palette holds 1 to 256");
  EXPECT_EQ(error_of("JASC-PAL\n0100\n0\n", F::JASC, "b.pal"),
            "b.pal: no colours (expected at least one R G B line)");
  EXPECT_EQ(error_of("JASC-PAL\n0200\n1\n0 0 0\n", F::JASC, "b.pal"),
            "b.pal:2: expected the version '0100', found '0200' (expected JASC-PAL, 0100, the "
            "number of colours, then R G B lines)");

  EXPECT_EQ(error_of("ff0000\n#12345\n", F::Hex, "c.hex"),
            "c.hex:2: malformed line '#12345' (expected rrggbb, #rrggbb or #rrggbbaa in "
            "hexadecimal)");
  EXPECT_EQ(error_of("\n; only a comment\n", F::Hex, "c.hex"),
            "c.hex: no colours (expected at least one rrggbb line)");

  std::string many;
  for (int i = 0; i < 257; ++i) many += "000000\n";
  EXPECT_EQ(error_of(many, F::Hex, "c.hex"),
            "c.hex:257: more than 256 colours (a palette holds 1 to 256)");
  std::string gimp = "GIMP Palette\n";
  for (int i = 0; i < 257; ++i) gimp += "1 2 3\n";
  EXPECT_EQ(error_of(gimp, F::GIMP, "a.gpl"),
            "a.gpl:258: more than 256 colours (a palette holds 1 to 256)");
}

TEST(PaletteFiles, TheExtensionChoosesTheFormat) {
  EXPECT_EQ(*palette_file_format("a.gpl"), PaletteFileFormat::GIMP);
  EXPECT_EQ(*palette_file_format("dir/A.GPL"), PaletteFileFormat::GIMP);
  EXPECT_EQ(*palette_file_format("a.pal"), PaletteFileFormat::JASC);
  EXPECT_EQ(*palette_file_format("a.hex"), PaletteFileFormat::Hex);
  EXPECT_EQ(*palette_file_format("a.txt"), PaletteFileFormat::Hex);
  Result<PaletteFileFormat> act = palette_file_format("photoshop.act");
  ASSERT_FALSE(act);
  EXPECT_EQ(act.error().message,
            "photoshop.act: unknown palette file type '.act' (expected .gpl for GIMP, .pal for "
            "JASC-PAL, .hex or .txt for a hex list)");
  EXPECT_FALSE(palette_file_format("no_extension"));
}

TEST(PaletteFiles, FilesAreWrittenWholeAndReadBack) {
  TempDir dir;
  const PaletteFile f{random_palette(40, 5), "Forty", 8, {}};
  for (const char* name : {"p.gpl", "p.pal", "p.hex", "p.txt"}) {
    const fs::path path = dir.path() / name;
    Result<bool> written = write_palette_file(path, f);
    ASSERT_TRUE(written) << written.error().message;
    EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
    Result<PaletteFile> back = read_palette_file(path);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->palette, f.palette) << name;
  }
  Result<PaletteFile> missing = read_palette_file(dir.path() / "missing.gpl");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cannot open the file for reading"), std::string::npos);
  Result<bool> bad = write_palette_file(dir.path() / "p.act", f);
  ASSERT_FALSE(bad);
  EXPECT_FALSE(fs::exists(dir.path() / "p.act"));
  {
    std::ofstream riff(dir.path() / "riff.pal", std::ios::binary);
    riff << "RIFF\x10\0\0\0PAL data";
  }
  Result<PaletteFile> riff = read_palette_file(dir.path() / "riff.pal");
  ASSERT_FALSE(riff);
  EXPECT_NE(riff.error().message.find("a RIFF (Microsoft) palette"), std::string::npos);
  // The error of a file names the file.
  {
    std::ofstream bad_file(dir.path() / "bad.gpl");
    bad_file << "GIMP Palette\n1 2 3\n4 5\n";
  }
  Result<PaletteFile> bad_read = read_palette_file(dir.path() / "bad.gpl");
  ASSERT_FALSE(bad_read);
  EXPECT_EQ(bad_read.error().message, (dir.path() / "bad.gpl").string() +
                                          ":3: malformed line '4 5' (expected R G B [name], each "
                                          "0-255)");
}

// The temporary is made exclusively under a name of its own: a file or a
// symlink at "P.tmp" (another user's, in a shared folder) is left alone.
TEST(PaletteFiles, WritingLeavesAFileOrSymlinkAtTheOldTemporaryNameAlone) {
  TempDir dir;
  const fs::path victim = dir.path() / "victim.txt", path = dir.path() / "p.gpl";
  {
    std::ofstream v(victim);
    v << "keep me\n";
  }
  fs::create_symlink(victim, path.string() + ".tmp");
  const PaletteFile f{random_palette(4, 9), "Four", 4, {}};
  Result<bool> written = write_palette_file(path, f);
  ASSERT_TRUE(written) << written.error().message;
  std::ifstream v(victim);
  std::string line;
  std::getline(v, line);
  EXPECT_EQ(line, "keep me");
  EXPECT_TRUE(fs::is_symlink(path.string() + ".tmp"));
  EXPECT_EQ(read_palette_file(path)->palette, f.palette);
  // Nothing else is left beside it.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    files += fs::is_regular_file(e.symlink_status()) ? 1 : 0;
  EXPECT_EQ(files, 2u);  // victim.txt and p.gpl
}

}  // namespace
}  // namespace colourconv::fb
