// colourconv compare, run as a user runs it: two PNGs (made from raw RGB
// bytes with colourconv image), the CIEDE2000 figures as KEY lines and as
// JSON, the figure `image --palette N --json` reports for its own result,
// and bad input refused with one line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_fixture.hpp"

namespace {

using namespace cli_test;
namespace fs = std::filesystem;

class Compare : public Cli {
 protected:
  // A PNG of RGB888 bytes, w × h.
  fs::path png(const std::string& name, int w, int h, const std::string& rgb) {
    const fs::path raw = write(name + ".raw", rgb);
    const fs::path out = dir_ / (name + ".png");
    const Outcome r =
        run({"image", raw.string(), out.string(), "--raw", "--width", std::to_string(w), "--height",
             std::to_string(h), "--in-format", "RGB888"});
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  }
};

// The example of image_difference.hpp: (0, 0, 0), (255, 255, 255) against
// two blacks is ΔE00 0 and 100 (white is L* 100, black L* 0): mean 50,
// p95 and max 100.
TEST_F(Compare, BlackAndWhiteAgainstBlackIsFiftyOnAverage) {
  const fs::path ref = png("ref", 2, 1, std::string("\0\0\0\xff\xff\xff", 6));
  const fs::path test = png("test", 2, 1, std::string(6, '\0'));
  const Outcome r = run({"compare", ref.string(), test.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "mean_delta_e_2000 50.000000\np95_delta_e_2000 100.000000\nmax_delta_e_2000 "
            "100.000000\npixels 2\nspace srgb\n");
  const Outcome same = run({"compare", ref.string(), ref.string(), "--json"});
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(json(same)["mean_delta_e_2000"], 0.0);
  EXPECT_EQ(json(same)["max_delta_e_2000"], 0.0);
}

// A quantised image scored by compare gives the figure the quantiser reports.
TEST_F(Compare, ScoresAQuantisedImageAsTheQuantiserDoes) {
  std::string rgb;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x)
      rgb += {static_cast<char>(8 * x), static_cast<char>(10 * y), static_cast<char>(x * y % 256)};
  const fs::path original = png("original", 32, 24, rgb);
  const fs::path quantised = dir_ / "q.png";
  const Outcome q =
      run({"image", original.string(), quantised.string(), "--palette", "16", "--json"});
  ASSERT_EQ(q.status, 0) << q.err;
  const Outcome c = run({"compare", original.string(), quantised.string(), "--json"});
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NEAR(json(c)["mean_delta_e_2000"].get<double>(),
              json(q)["mean_delta_e_2000"].get<double>(), 1e-6);  // both printed to 6 decimals
  EXPECT_EQ(json(c)["p95_delta_e_2000"], json(q)["p95_delta_e_2000"]);
  EXPECT_GT(json(c)["mean_delta_e_2000"].get<double>(), 0.0);
}

TEST_F(Compare, BadInputIsOneLine) {
  const fs::path a = png("a", 2, 1, std::string(6, '\x40'));
  const fs::path b = png("b", 1, 2, std::string(6, '\x40'));
  Outcome r = run({"compare", a.string(), b.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "colourconv: " + b.string() + " is 1x2 but " + a.string() +
                       " is 2x1: compare needs images of one size\n");
  r = run({"compare", a.string(), (dir_ / "missing.png").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "colourconv: " + (dir_ / "missing.png").string() +
                       ": cannot open it: No such file or directory\n");
  r = run({"compare", a.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
