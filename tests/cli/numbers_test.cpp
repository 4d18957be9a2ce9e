// Finite extremes on the command line: a result that is not finite is
// refused in one line (exit 2), never printed as inf or nan or clamped into
// a hex code, and nothing is printed for the other colours either.
#include <limits>

#include "cli/cli_fixture.hpp"

namespace cli_test {
namespace {

using Numbers = Cli;

TEST_F(Numbers, AResultThatIsNotFiniteIsRefused) {
  const std::vector<std::vector<std::string>> cases = {
      {"convert", "srgb", "lab", "1e308", "0", "0"},
      {"convert", "srgb", "hex", "1e308", "0", "0"},
      {"convert", "srgb", "lab", "0.5", "0.5", "0.5", "1e308", "0", "0"},  // the second colour
      {"convert", "xyz", "lab", "0.5", "0.5", "0.5", "--white", "0,1"},
      {"delta-e", "1e308,0,0", "0,0,0"},
      {"describe", "xyz:1,0,0"},
  };
  for (const auto& args : cases) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << args[1] << " " << args[3] << ": " << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.find("inf"), std::string::npos) << r.err;
  }
  const Outcome lab = run({"convert", "srgb", "lab", "1e308", "0", "0"});
  EXPECT_EQ(lab.err,
            "colourconv: colour 1 (1e+308 0 0): its lab is not finite (a value overflows); "
            "expected values of a size the conversion can carry\n");
}

// Components near the largest double: their sum overflows, their ratios do
// not. (Before, x and y came out 0.)
TEST_F(Numbers, TheChromaticityOfHugeXyzIsItsRatios) {
  const Outcome r = run({"describe", "xyz:1e308,1e308,1e308"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("xy 0.333333 0.333333\n"), std::string::npos) << r.out;
}

// NaN and ±Inf in float pixels are converted by the rule the note states
// (NaN to 0, ±Inf to the ends of an integer format), and the reader says how
// many there are and where the first is (they became 0 unsaid).
TEST_F(Numbers, NonFiniteFloatPixelsAreNoted) {
  const float samples[] = {0.5f, std::numeric_limits<float>::quiet_NaN(),
                           0.5f, std::numeric_limits<float>::infinity(),
                           0.2f, 0.3f,
                           0.1f, 0.2f,
                           0.3f};
  const fs::path raw =
      write("f.raw", std::string(reinterpret_cast<const char*>(samples), sizeof samples));
  const Outcome r = run({"image", raw.string(), (dir_ / "out.raw").string(), "--raw", "--width",
                         "3", "--height", "1", "--in-format", "RGB32F", "--format", "RGB888"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "colourconv: " + raw.string() +
                       ": 2 samples are NaN or ±Inf (the first in pixel (0, 0)): integer formats "
                       "take NaN as 0 and ±Inf as the ends of their range, float ones keep NaN\n");
  const std::string out = read_file(dir_ / "out.raw");
  ASSERT_EQ(out.size(), 9u);
  EXPECT_EQ(static_cast<unsigned char>(out[1]), 0u);    // NaN
  EXPECT_EQ(static_cast<unsigned char>(out[3]), 255u);  // +Inf
  // Finite pixels say nothing.
  const float finite[] = {0.5f, 0.25f, 0.125f};
  const fs::path ok = write("ok.raw", std::string(reinterpret_cast<const char*>(finite), 12));
  EXPECT_EQ(run({"image", ok.string(), (dir_ / "ok.png").string(), "--raw", "--width", "1",
                 "--height", "1", "--in-format", "RGB32F"})
                .err,
            "");
}

}  // namespace
}  // namespace cli_test
