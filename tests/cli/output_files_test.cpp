// How the command line replaces an output file: through an exclusive
// temporary beside it, renamed into place, so that the file keeps its
// permissions, nothing but a regular file is ever replaced, a name that
// fits the file system is always writable, and a write that fails — here
// at a file-size limit — leaves the old file and no temporary behind.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "cli/cli_fixture.hpp"

namespace cli_test {
namespace {

class OutputFiles : public Cli {
 protected:
  // A side × side PPM of pseudo-random bytes, whose PNG does not compress
  // to nothing.
  fs::path noise_ppm(const std::string& name, int side, unsigned seed) {
    std::string data = fmt::format("P6\n{} {}\n255\n", side, side);
    const std::size_t bytes = 3 * static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
    data.reserve(data.size() + bytes);
    for (std::size_t i = 0; i < bytes; ++i) {
      seed = seed * 1103515245u + 12345u;
      data += static_cast<char>(seed >> 24);
    }
    return write(name, data);
  }
  fs::path ppm() { return noise_ppm("in.ppm", 64, 12345); }
  // colourconv with `args` under `ulimit -f 4` (4 KiB), stderr to "err":
  // the wait status.
  int run_with_file_limit(const std::vector<std::string>& args) {
    std::string command = "ulimit -f 4; exec " + quote(COLOURCONV_EXE);
    for (const std::string& a : args) command += ' ' + quote(a);
    command += " 2>" + quote((dir_ / "err").string());
    return std::system(("bash -c " + quote(command)).c_str());
  }
  // The scratch folder's names that look like a writer's temporary.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> t;
    for (const std::string& n : files())
      if (n.ends_with(".tmp")) t.push_back(n);
    return t;
  }
  static unsigned mode_of(const fs::path& p) {
    struct stat st {};
    EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
    return st.st_mode & 07777;
  }
};

TEST_F(OutputFiles, AReplacedFileKeepsItsPermissions) {
  const fs::path out = write("out.png", "old");
  ASSERT_EQ(::chmod(out.c_str(), 0600), 0);
  const Outcome r = run({"image", ppm().string(), out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(out).substr(1, 3), "PNG");
  EXPECT_EQ(mode_of(out), 0600u);
  EXPECT_TRUE(temporaries().empty());
}

// rename() would put a regular file in the place of a symlink, FIFO or
// device: each is refused in one line, and left as it was.
TEST_F(OutputFiles, SymlinksAndSpecialFilesAtTheOutputAreRefused) {
  const fs::path in = ppm(), victim = write("victim.png", "keep me");
  const fs::path link = dir_ / "link.png", fifo = dir_ / "fifo.png";
  fs::create_symlink(victim, link);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  for (const fs::path& out : {link, fifo}) {
    const Outcome r = run({"image", in.string(), out.string()});
    EXPECT_NE(r.status, 0) << out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(read_file(victim), "keep me");
  EXPECT_TRUE(temporaries().empty());
}

// A 253-byte name is legal (255 is the limit); the temporary beside it is
// cut to fit, not refused by the file system.
// A hard-linked output would be split by the rename (this name a new file,
// the others the old contents): refused, both names untouched.
TEST_F(OutputFiles, AHardLinkedOutputIsRefused) {
  const fs::path in = ppm(), out = write("out.png", "old"), other = dir_ / "other.png";
  ASSERT_EQ(::link(out.c_str(), other.c_str()), 0);
  const Outcome r = run({"image", in.string(), out.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "colourconv: " + out.string() +
                       ": is one of 2 hard links to a file; replacing it would leave the other "
                       "names the old contents (write elsewhere, or remove the other links)\n");
  EXPECT_EQ(read_file(out), "old");
  EXPECT_EQ(read_file(other), "old");
  EXPECT_TRUE(temporaries().empty());
  fs::remove(other);
  EXPECT_EQ(run({"image", in.string(), out.string()}).status, 0);
}

TEST_F(OutputFiles, ANameNearTheLimitIsWritten) {
  const fs::path out = dir_ / (std::string(249, 'n') + ".png");
  const Outcome r = run({"image", ppm().string(), out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out));
  EXPECT_TRUE(temporaries().empty());
}

// Past `ulimit -f` the write fails (the command ignores SIGXFSZ), for every
// file type: a failure status, the old file intact and no temporary left.
// (BMP and Targa: OpenImageIO's writers report success, so the file's size
// is checked; JPEG is written through libjpeg with an error manager that
// returns, where OpenImageIO's let libjpeg end the process.)
TEST_F(OutputFiles, AFileSizeLimitFailsTheWriteAndKeepsTheOldFile) {
  const fs::path in = ppm();
  for (const char* type : {"png", "tif", "bmp", "tga", "jpg", "exr", "raw"}) {
    const fs::path out = write(std::string("out.") + type, "old");
    const int raw = run_with_file_limit({"image", in.string(), out.string()});
    ASSERT_TRUE(WIFEXITED(raw)) << type << ": killed by signal " << WTERMSIG(raw);
    EXPECT_EQ(WEXITSTATUS(raw), 1) << type << ": a failed write is the system's, not bad input";
    const std::string err = read_file(dir_ / "err");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << type << ": " << err;
    // colourconv's line, naming the file (libjpeg's default handler printed
    // its own and ended the process).
    EXPECT_EQ(err.rfind("colourconv: " + out.string() + ": ", 0), 0u) << type << ": " << err;
    EXPECT_EQ(read_file(out), "old") << type;
    EXPECT_TRUE(temporaries().empty()) << type << ": " << temporaries().front();
  }
}

// The palette is written after the image: an image that fails leaves no
// palette file of it (here at a file-size limit the small palette would
// pass).
TEST_F(OutputFiles, AFailedImageLeavesNoPaletteFile) {
  const fs::path in = noise_ppm("noise.ppm", 256, 7), out = dir_ / "out.png",
                 pal = dir_ / "out.gpl";
  const int raw = run_with_file_limit(
      {"image", in.string(), out.string(), "--palette", "4", "--save-palette", pal.string()});
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_NE(WEXITSTATUS(raw), 0) << read_file(dir_ / "err");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(pal));
  EXPECT_TRUE(temporaries().empty());
  // Without the limit both are written, the palette the image's own.
  const Outcome r =
      run({"image", in.string(), out.string(), "--palette", "4", "--save-palette", pal.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(read_file(pal).find("GIMP Palette"), std::string::npos);
}

// Numbered frames of colour cycling stand or fall together: when the third
// cannot be written (a folder stands at its name), neither of the first two
// is left.
TEST_F(OutputFiles, CyclingFramesAreWrittenAllOrNone) {
  const fs::path in = ppm(), out = dir_ / "frame.png";
  fs::create_directory(dir_ / "frame-0002.png");
  const Outcome r = run({"image", in.string(), out.string(), "--palette", "vga16", "--cycle",
                         "1:15:1", "--frames", "3"});
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "frame-0000.png"));
  EXPECT_FALSE(fs::exists(dir_ / "frame-0001.png"));
  EXPECT_TRUE(temporaries().empty());
  fs::remove(dir_ / "frame-0002.png");
  const Outcome ok = run({"image", in.string(), out.string(), "--palette", "vga16", "--cycle",
                          "1:15:1", "--frames", "3"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  for (const char* name : {"frame-0000.png", "frame-0001.png", "frame-0002.png"})
    EXPECT_TRUE(fs::is_regular_file(dir_ / name)) << name;
}

// SIGTERM in the middle of writing a large PNG: the process ends by the
// signal, as it would have, and its temporary file is gone with it.
TEST_F(OutputFiles, ASignalDuringTheWriteLeavesNoTemporary) {
  const fs::path in = noise_ppm("big.ppm", 3000, 99), out = write("out.png", "old");
  const fs::path err = dir_ / "err";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (std::freopen(err.c_str(), "w", stderr) == nullptr) ::_exit(126);
    ::execl(COLOURCONV_EXE, COLOURCONV_EXE, "image", in.c_str(), out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Until the temporary is there (the PNG of 27 MB of noise takes about a
  // second to compress), then a moment more, then the signal.
  bool seen = false;
  int status = 0;
  for (int i = 0; i < 40000 && !seen; ++i) {
    seen = !temporaries().empty();
    if (!seen) {
      ASSERT_EQ(::waitpid(pid, &status, WNOHANG), 0) << "the run ended before it was signalled";
      ::usleep(250);
    }
  }
  ASSERT_TRUE(seen);
  ::usleep(20000);
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_TRUE(temporaries().empty()) << temporaries().front();
  EXPECT_EQ(read_file(out), "old");
}

}  // namespace
}  // namespace cli_test
