// Finite extremes on the command line: a result that is not finite is
// refused in one line (exit 2), never printed as inf or nan or clamped into
// a hex code, and nothing is printed for the other colours either.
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

}  // namespace
}  // namespace cli_test
