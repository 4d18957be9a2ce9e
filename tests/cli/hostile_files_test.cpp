// Damaged and hostile input files, run as a user would run them: each is
// made here from a good file written by colourconv itself, then broken in
// one place. Whatever the damage, the process must not crash; data that
// ends early is an error, not a note.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "cli/cli_fixture.hpp"
#include "png_bytes.hpp"

namespace cli_test {
namespace {

class HostileFiles : public Cli {
 protected:
  // A 64 × 64 PPM of pseudo-random bytes (a file that does not compress to
  // nothing, so that cutting it loses pixels).
  fs::path noise_ppm() {
    std::string data = "P6\n64 64\n255\n";
    unsigned seed = 2024;
    for (int i = 0; i < 64 * 64 * 3; ++i) {
      seed = seed * 1103515245u + 12345u;
      data += static_cast<char>(seed >> 24);
    }
    return write("noise.ppm", data);
  }

  // `name` written by colourconv from the noise image, tagged Display P3 so
  // that it embeds an ICC profile: its bytes.
  std::string tagged(const std::string& name) {
    const Outcome r =
        run({"image", noise_ppm().string(), (dir_ / name).string(), "--to", "display-p3"});
    EXPECT_EQ(r.status, 0) << r.err;
    return read_file(dir_ / name);
  }

  static std::uint32_t get32(const std::string& s, std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
  }
  static void put32(std::string& s, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
      s[at + static_cast<std::size_t>(i)] = static_cast<char>(v >> (24 - 8 * i));
  }
  // Where the embedded profile starts: its signature 'acsp' is at byte 36
  // of the profile (ICC.1:2010, 7.2.8). TIFF and JPEG store the profile's
  // bytes as they are (a TIFF tag, APP2 segments), so it can be found and
  // patched in place.
  static std::size_t profile_start(const std::string& file) {
    const std::size_t signature = file.find("acsp");
    EXPECT_NE(signature, std::string::npos);
    EXPECT_GE(signature, 36u);
    return signature - 36;
  }
  // run() in a child of its own, so that the peak resident memory (KiB)
  // getrusage reports for that child's children is this run's alone, not
  // the largest of every run the test process has waited for.
  Outcome run_measured(const std::vector<std::string>& args, long& peak_kib) {
    const fs::path peak_file = dir_ / "peak";
    const pid_t child = ::fork();
    if (child == 0) {
      const Outcome r = run(args);
      struct rusage usage {};
      ::getrusage(RUSAGE_CHILDREN, &usage);
      std::ofstream(peak_file) << usage.ru_maxrss;
      std::_Exit(r.status);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    Outcome r;
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(dir_ / "out");
    r.err = read_file(dir_ / "err");
    peak_kib = std::stol("0" + read_file(peak_file));
    return r;
  }
  // Entry `i` of the profile's tag table (after the 128-byte header and
  // the tag count): signature, offset, size, 4 bytes each.
  static std::size_t tag_entry(std::size_t profile, std::uint32_t i) {
    return profile + 132 + 12 * i;
  }
};

// OpenImageIO 2.4 decodes an embedded profile's tags inside ImageInput::open
// and reads wherever a bad tag entry points: before the guard in the
// OpenImageIO module, each of these ended in SIGSEGV (exit 139). Little CMS
// then reads the profile as far as it can (here: all but the damaged
// text), so the file is read as Display P3.
TEST_F(HostileFiles, ADamagedProfileInATiffOrJpegIsNotACrash) {
  for (const std::string ext : {"tif", "jpg"}) {
    const std::string good = tagged("good." + ext);
    const std::size_t profile = profile_start(good);
    ASSERT_GT(get32(good, profile + 128), 1u) << "tag count";
    // The first two tags are the description and the copyright, both
    // multi-localised text ('mluc').
    ASSERT_EQ(good.substr(tag_entry(profile, 0), 4), "desc");
    ASSERT_EQ(good.substr(tag_entry(profile, 1), 4), "cprt");
    const std::size_t desc = profile + get32(good, tag_entry(profile, 0) + 4);
    const std::size_t cprt = profile + get32(good, tag_entry(profile, 1) + 4);
    ASSERT_EQ(good.substr(desc, 4), "mluc");
    struct Damage {
      const char* what;
      std::function<void(std::string&)> apply;
    };
    const Damage damages[] = {
        // The offset wraps round in 32 bits and passes the bounds check.
        {"tag offset 2^32 - 16",
         [&](std::string& f) { put32(f, tag_entry(profile, 0) + 4, 0xFFFFFFF0u); }},
        // A 'text' tag's text is its size − 8 bytes, a 'desc' tag's size − 12:
        // unchecked, a small size wraps round to 4 GiB.
        {"text tag of size 0",
         [&](std::string& f) {
           f.replace(cprt, 4, "text");
           put32(f, tag_entry(profile, 1) + 8, 0);
         }},
        {"desc tag of size 4",
         [&](std::string& f) {
           f.replace(cprt, 4, "desc");
           put32(f, tag_entry(profile, 1) + 8, 4);
         }},
        // mluc: record 0's string offset (at byte 24 of the tag), 2 GiB past it.
        {"string offset 2^31 - 1", [&](std::string& f) { put32(f, desc + 24, 0x7FFFFFFFu); }},
    };
    for (const Damage& d : damages) {
      std::string bad = good;
      d.apply(bad);
      const fs::path in = write("bad." + ext, bad);
      const Outcome r = run({"image", in.string(), (dir_ / "out.png").string(), "--json"});
      EXPECT_EQ(r.status, 0) << ext << ", " << d.what << ": " << r.err;
      if (r.status == 0) {
        EXPECT_EQ(json(r)["in_space"], "display-p3") << ext << ", " << d.what;
      }
    }
  }
}

// A TIFF or JPEG cut in half: OpenImageIO reads what is there and reports the
// rest as an error of a read it calls successful. That is bad input: exit 2,
// one line naming the file once, and no output.
TEST_F(HostileFiles, AFileThatEndsEarlyIsAnError) {
  const Outcome made = run({"image", noise_ppm().string(), (dir_ / "whole.tif").string()});
  ASSERT_EQ(made.status, 0) << made.err;
  ASSERT_EQ(run({"image", (dir_ / "noise.ppm").string(), (dir_ / "whole.jpg").string()}).status, 0);
  for (const std::string ext : {"tif", "jpg"}) {
    const std::string whole = read_file(dir_ / ("whole." + ext));
    const fs::path cut = write("cut." + ext, whole.substr(0, whole.size() / 2));
    const Outcome r = run({"image", cut.string(), (dir_ / "out.png").string()});
    EXPECT_EQ(r.status, 2) << ext << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("ends early"), std::string::npos) << r.err;
    const std::string name = cut.string();
    EXPECT_EQ(r.err.find(name), r.err.rfind(name)) << "the file is named once: " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.png")) << ext;
  }
}

// A PNG whose header claims 8000 × 8000 RGB (192 MB) and whose data ends
// after 400 KB (16 of its rows): quantising needs the whole image, but its
// memory is taken as rows are decoded, so the failed read costs what the
// file held. (The image was zero-filled first: the run's peak was over
// 192 MB.)
TEST_F(HostileFiles, AFileThatEndsEarlyCostsOnlyWhatItHeld) {
  const std::uint32_t side = 8000, row = 1 + 3 * side;  // a filter byte, then RGB
  std::string png = colourconv::test::rgb_png_start(side, side);
  // One IDAT that claims the whole image, holding a zlib stream (RFC 1950:
  // 0x78 0x01) of stored deflate blocks (RFC 1951, 3.2.4: a header byte,
  // LEN, ~LEN, the bytes), one a row, cut after 400 KB.
  colourconv::test::put_be32(png, row * side + 64 * side);
  png += "IDAT";
  png += std::string("\x78\x01", 2);
  unsigned seed = 7;
  while (png.size() < 400000) {
    png += '\0';  // not the final block; stored
    png += static_cast<char>(row & 0xFF);
    png += static_cast<char>(row >> 8);
    png += static_cast<char>(~row & 0xFF);
    png += static_cast<char>((~row >> 8) & 0xFF);
    png += '\0';  // the row's filter: none
    for (std::uint32_t i = 1; i < row; ++i) {
      seed = seed * 1103515245u + 12345u;
      png += static_cast<char>(seed >> 24);
    }
  }
  const fs::path cut = write("cut.png", png);
  long peak = 0;
  const Outcome r =
      run_measured({"image", cut.string(), (dir_ / "out.png").string(), "--palette", "16"}, peak);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("cut.png: not a readable PNG"), std::string::npos) << r.err;
  // Below the image's 192 MB, which zero-filling it cost whole (a peak of
  // 195 MB); AddressSanitizer's own memory takes this run to about 106 MB.
  EXPECT_LT(peak, 150 * 1024) << "peak resident memory (KiB) of the run";
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}

TEST_F(HostileFiles, MaxPixelsSetsTheLimit) {
  const fs::path in = noise_ppm();  // 64 × 64 = 4096 pixels
  const fs::path out = dir_ / "out.png";
  EXPECT_EQ(run({"image", in.string(), out.string(), "--max-pixels", "4096"}).status, 0);
  const Outcome over = run({"image", in.string(), out.string(), "--max-pixels", "4095"});
  EXPECT_EQ(over.status, 2);
  EXPECT_EQ(over.err, "colourconv: " + in.string() +
                          ": 64x64 is 4096 pixels, more than the limit of 4095; expected a "
                          "smaller image, or a higher pixel limit\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"image", in.string(), out.string(), "--max-pixels", "0"},
        {"compare", in.string(), in.string(), "--max-pixels", "100"},
        {"composite", in.string(), in.string(), out.string(), "--max-pixels", "100"}}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << args[0];
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// A raw dump's stride is bounded by the file: with two rows or more the file
// holds every stride but the last; a one-row dump's stride is not allocated
// (4 GB of padding, before). Bytes after the image are read past with a note.
TEST_F(HostileFiles, ARawStrideIsBoundedByTheFile) {
  const fs::path raw = write("in.raw", std::string(768, '\x40'));  // 256 RGB888 pixels
  const std::vector<std::string> one_row = {"image",    raw.string(),  (dir_ / "out.png").string(),
                                            "--raw",    "--width",     "256",
                                            "--height", "1",           "--in-format",
                                            "RGB888",   "--in-stride", "4000000000"};
  long peak = 0;
  const Outcome r = run_measured(one_row, peak);
  EXPECT_EQ(r.status, 0) << r.err;
  // The stride's 4 GB was allocated whole before; the bound leaves room for
  // AddressSanitizer's own memory.
  EXPECT_LT(peak, 256 * 1024) << "peak resident memory (KiB) of the run";
  std::vector<std::string> two_rows = one_row;
  two_rows[5] = "128", two_rows[7] = "2";
  const Outcome t = run(two_rows);
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("is 768 bytes, 4000000384 expected"), std::string::npos) << t.err;
  // 16 × 16 is the whole file; 16 × 8 leaves 384 bytes.
  std::vector<std::string> half = one_row;
  half.resize(10);
  half[5] = "16", half[7] = "8";
  const Outcome h = run(half);
  EXPECT_EQ(h.status, 0) << h.err;
  EXPECT_EQ(h.err, "colourconv: " + raw.string() +
                       ": 384 bytes after the image were not read (16x8 RGB888 with stride 48 is "
                       "384 bytes)\n");
  half[7] = "16";
  EXPECT_EQ(run(half).err, "");
}

// Exit status 2 is bad input, a file that does not exist included; 1 is the
// system's failure (a file-size limit, a missing module: OutputFiles and
// Module).
TEST_F(HostileFiles, AMissingFileOrFolderIsBadInput) {
  const fs::path in = noise_ppm();
  const Outcome missing =
      run({"image", (dir_ / "nothing.png").string(), (dir_ / "o.png").string()});
  EXPECT_EQ(missing.status, 2) << missing.err;
  const Outcome folder = run({"image", in.string(), (dir_ / "no" / "o.png").string()});
  EXPECT_EQ(folder.status, 2) << folder.err;
  EXPECT_NE(folder.err.find("No such file or directory"), std::string::npos) << folder.err;
  const Outcome spectrum = run({"spectrum", (dir_ / "nothing.csv").string()});
  EXPECT_EQ(spectrum.status, 2) << spectrum.err;
}

}  // namespace
}  // namespace cli_test
