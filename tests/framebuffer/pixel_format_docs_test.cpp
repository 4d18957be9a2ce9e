// docs/pixel-formats.md is the user's table of every format's bytes and bits:
// each row must be what the descriptors say.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "colourconv/fb/pixel_format.hpp"

namespace colourconv::fb {
namespace {

TEST(PixelFormatDocs, EveryFormatHasItsRowInTheTable) {
  std::ifstream file(COLOURCONV_SOURCE_DIR "/docs/pixel-formats.md");
  ASSERT_TRUE(file) << "docs/pixel-formats.md is missing";
  std::stringstream text;
  text << file.rdbuf();
  for (const PixelFormat& f : pixel_formats()) {
    std::string aliases;
    for (const FormatAlias& a : pixel_format_aliases())
      if (a.format == f.name) aliases += (aliases.empty() ? "" : ", ") + std::string(a.alias);
    const std::string row = "| " + std::string(f.name) + " | " + std::to_string(f.bits_per_pixel) +
                            " | " + describe_layout(f) + " | " +
                            std::string(alpha_kind_name(f.alpha)) + " | " + aliases + " |";
    EXPECT_NE(text.str().find(row + "\n"), std::string::npos) << "missing or stale row: " << row;
  }
}

}  // namespace
}  // namespace colourconv::fb
