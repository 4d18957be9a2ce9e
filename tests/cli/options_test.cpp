// Options that were ignored, silently replaced, or that let a slip of the
// keyboard destroy a file: each now does what it says or is refused in one
// line (exit 2).
#include <unistd.h>

#include <set>

#include "cli/cli_fixture.hpp"

namespace cli_test {
namespace {

using Options = Cli;

// --stride and --scan lay out a raw dump; given for an image file they did
// nothing.
TEST_F(Options, LayoutOptionsForAnImageFileAreRefused) {
  const std::string in = example("ocean.png"), out = (dir_ / "out.png").string();
  const Outcome stride = run({"image", in, out, "--stride", "400"});
  EXPECT_EQ(stride.status, 2);
  EXPECT_EQ(stride.err, "colourconv: --stride 400: only a raw dump has a stride; " + out +
                            " is an image file\n");
  const Outcome scan = run({"image", in, out, "--scan", "interleave:2"});
  EXPECT_EQ(scan.status, 2);
  EXPECT_EQ(std::count(scan.err.begin(), scan.err.end(), '\n'), 1) << scan.err;
  EXPECT_FALSE(fs::exists(out));
  // For a raw output both apply.
  const Outcome raw =
      run({"image", in, (dir_ / "out.raw").string(), "--stride", "400", "--scan", "interleave:2"});
  EXPECT_EQ(raw.status, 0) << raw.err;
  // ocean.png is INDEXED4: rows of 48 bytes, strides of 400 but the last.
  EXPECT_EQ(fs::file_size(dir_ / "out.raw"), 400u * 47 + 48);
}

// A palette's colours go into the --format asked for (it became INDEXED8).
TEST_F(Options, APaletteGoesIntoTheFormatAskedFor) {
  const std::string in = example("ocean.png");
  for (const std::string format : {"RGB888", "GREY1", "INDEXED2"}) {
    const Outcome r = run({"image", in, (dir_ / (format + ".png")).string(), "--palette", "4",
                           "--format", format, "--json"});
    ASSERT_EQ(r.status, 0) << format << ": " << r.err;
    EXPECT_EQ(json(r)["out_format"], format);
  }
  // RGB888 holds the four colours as they are: a posterised image.
  const Outcome raw =
      run({"image", in, (dir_ / "four.raw").string(), "--palette", "4", "--format", "RGB888"});
  ASSERT_EQ(raw.status, 0) << raw.err;
  const std::string bytes = read_file(dir_ / "four.raw");
  std::set<std::string> colours;
  for (std::size_t i = 0; i + 3 <= bytes.size(); i += 3) colours.insert(bytes.substr(i, 3));
  EXPECT_LE(colours.size(), 4u);
  EXPECT_GE(colours.size(), 2u);
  // Cycling needs the palette: refused with the reason.
  const Outcome cycle = run({"image", in, (dir_ / "c.gif").string(), "--palette", "vga16",
                             "--cycle", "2:5:1", "--frames", "2", "--format", "RGB888"});
  EXPECT_EQ(cycle.status, 2);
  EXPECT_NE(cycle.err.find("--format RGB888 holds no palette"), std::string::npos) << cycle.err;
}

// OUT naming IN, by the same name or a hard link: refused unless --in-place.
TEST_F(Options, WritingOverTheInputNeedsInPlace) {
  const fs::path in = dir_ / "in.png", link = dir_ / "link.png";
  fs::copy_file(example("ocean.png"), in);
  ASSERT_EQ(::link(in.c_str(), link.c_str()), 0);
  const std::string original = read_file(in);
  for (const fs::path& out : {in, link}) {
    const Outcome r = run({"image", in.string(), out.string(), "--to", "display-p3"});
    EXPECT_EQ(r.status, 2) << out;
    EXPECT_NE(r.err.find("--in-place"), std::string::npos) << r.err;
    EXPECT_EQ(read_file(in), original);
  }
  const Outcome c = run({"composite", in.string(), example("ocean.png"), in.string()});
  EXPECT_EQ(c.status, 2) << c.err;
  EXPECT_EQ(read_file(in), original);
  // A file of two names is refused even in place (OutputFiles.AHardLinkedOutputIsRefused).
  EXPECT_EQ(run({"image", in.string(), in.string(), "--in-place"}).status, 2);
  fs::remove(link);
  const Outcome r = run({"image", in.string(), in.string(), "--to", "display-p3", "--in-place"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_file(in), original);
  const Outcome d = run({"image", in.string(), "--describe", "--json"});
  EXPECT_EQ(json(d)["space"], "display-p3");
}

// File names need not be UTF-8; JSON strings must be. The report escapes
// each stray byte as \xNN (it failed after the output was written).
TEST_F(Options, JsonOfANonUtf8NameIsEscaped) {
  const fs::path in = dir_ / "bad\xff.png", out = dir_ / "out\xfe.png";
  fs::copy_file(example("ocean.png"), in);
  const Outcome r = run({"image", in.string(), out.string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = json(r);
  EXPECT_EQ(j["in_file"], (dir_ / "bad\\xff.png").string());
  EXPECT_EQ(j["out_file"], (dir_ / "out\\xfe.png").string());
  EXPECT_TRUE(fs::exists(out));
  // Well-formed UTF-8 stays as it is.
  const fs::path utf8 = dir_ / "caf\xc3\xa9.png";
  fs::copy_file(example("ocean.png"), utf8);
  const Outcome u = run({"image", utf8.string(), "--describe", "--json"});
  ASSERT_EQ(u.status, 0) << u.err;
  EXPECT_EQ(json(u)["file"], utf8.string());
}

// A spectral CSV saved by an editor that writes a byte-order mark, and one
// with classic Mac OS line ends (a lone CR), read as the plain file does.
TEST_F(Options, SpectralCsvWithABomOrLoneCrsReads) {
  const std::string plain = read_file(example("orange_reflectance.csv"));
  std::string cr = plain;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  const Outcome expected = run({"spectrum", example("orange_reflectance.csv")});
  ASSERT_EQ(expected.status, 0) << expected.err;
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"bom.csv", "\xEF\xBB\xBF" + plain}, {"cr.csv", cr}}) {
    const Outcome r = run({"spectrum", write(name, text).string()});
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, expected.out) << name;
  }
}

}  // namespace
}  // namespace cli_test
