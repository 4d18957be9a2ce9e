// The OpenImageIO module as the command line meets it: files other than PNG,
// palette BMP, GIF and raw dumps need it and find it beside the program or on
// COLOURCONV_MODULE_PATH; without it they fail with one line naming it, and
// everything else works and never loads it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"

namespace {

using namespace cli_test;
namespace fs = std::filesystem;

// Sets an environment variable for the programs the test runs, and puts the
// old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class Module : public Cli {
 protected:
  // A 4×2 RGB888 PPM, which only OpenImageIO reads.
  fs::path ppm() {
    std::string data = "P6\n4 2\n255\n";
    for (int i = 0; i < 8; ++i) data += std::string{char(i * 30), char(100), char(200 - i * 20)};
    return write("in.ppm", data);
  }
  fs::path folder(const std::string& name) {
    const fs::path p = dir_ / name;
    fs::create_directories(p);
    return p;
  }
  static std::string png() { return example("ocean.png"); }
};

TEST_F(Module, FilesThatNeedOpenImageIoFailInOneLineNamingTheModule) {
  const fs::path empty = folder("empty");
  const ScopedEnv path("COLOURCONV_MODULE_PATH", empty.string());
  const fs::path in = ppm();
  const Outcome r = run({"image", in.string(), (dir_ / "x.png").string()});
  EXPECT_EQ(r.status, 1) << "a part of the installation missing is not bad input";
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(in.string() +
                       ": reading PPM needs the OpenImageIO module libcolourconv-oiio.so: " +
                       (empty / "libcolourconv-oiio.so").string()),
            std::string::npos)
      << r.err;
  const Outcome w = run({"image", png(), (dir_ / "x.tif").string()});
  EXPECT_EQ(w.status, 1);
  EXPECT_EQ(std::count(w.err.begin(), w.err.end(), '\n'), 1) << w.err;
  EXPECT_NE(w.err.find("x.tif: writing TIFF needs the OpenImageIO module libcolourconv-oiio.so: "),
            std::string::npos)
      << w.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  EXPECT_FALSE(fs::exists(dir_ / "x.tif"));
}

TEST_F(Module, PngPaletteBmpGifAndRawNeedNoModule) {
  const ScopedEnv path("COLOURCONV_MODULE_PATH", folder("empty").string());
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"image", png(), (dir_ / "a.png").string(), "--to", "display-p3"},
           {"image", (dir_ / "a.png").string(), (dir_ / "b.png").string()},
           {"image", png(), (dir_ / "c.bmp").string()},
           {"image", (dir_ / "c.bmp").string(), (dir_ / "d.png").string()},
           {"image", png(), (dir_ / "e.gif").string(), "--cycle", "2:5:1", "--frames", "2"},
           {"image", png(), (dir_ / "f.raw").string(), "--format", "RGB565"},
       }) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 0) << args[2] << ": " << r.err;
  }
}

TEST_F(Module, ModulePathFoldersAreSearchedInOrder) {
  const fs::path mods = folder("mods");
  fs::copy_file(COLOURCONV_OIIO_MODULE, mods / "libcolourconv-oiio.so");
  const ScopedEnv path("COLOURCONV_MODULE_PATH",
                       (dir_ / "nowhere").string() + "::" + mods.string());
  const Outcome r = run({"image", ppm().string(), (dir_ / "x.png").string(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json(r)["in_format"], "RGB888");
}

// A module that is there but cannot be opened is the error: a copy further
// down the path is not tried in its place.
TEST_F(Module, ABrokenModuleIsReportedNotSkipped) {
  const fs::path bad = folder("bad"), mods = folder("mods");
  write("bad/libcolourconv-oiio.so", "not a shared object");
  fs::copy_file(COLOURCONV_OIIO_MODULE, mods / "libcolourconv-oiio.so");
  const ScopedEnv path("COLOURCONV_MODULE_PATH", bad.string() + ":" + mods.string());
  const Outcome r = run({"image", ppm().string(), (dir_ / "x.png").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("needs the OpenImageIO module libcolourconv-oiio.so: " +
                       (bad / "libcolourconv-oiio.so").string()),
            std::string::npos)
      << r.err;
}

// The dynamic loader's own account (LD_DEBUG=libs, on stderr) of what a run
// loaded: colours and PNGs load neither the module nor OpenImageIO; a PPM
// loads both, from beside the program.
TEST_F(Module, OnlyFilesThatNeedItLoadOpenImageIo) {
  const ScopedEnv debug("LD_DEBUG", "libs");
  const auto loaded = [](const Outcome& r, const std::string& library) {
    return r.err.find(library) != std::string::npos;
  };
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--version"},
           {"convert", "srgb", "lab", "1", "0", "0"},
           {"image", png(), (dir_ / "a.png").string()},
       }) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 0) << args[0];
    EXPECT_FALSE(loaded(r, "libcolourconv-oiio")) << args[0];
    EXPECT_FALSE(loaded(r, "libOpenImageIO")) << args[0];
  }
  const Outcome r = run({"image", ppm().string(), (dir_ / "b.png").string()});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(loaded(r, "lib/colourconv/libcolourconv-oiio.so"));
  EXPECT_TRUE(loaded(r, "libOpenImageIO"));
}

}  // namespace
