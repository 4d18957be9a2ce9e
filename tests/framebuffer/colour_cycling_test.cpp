#include "colourconv/fb/colour_cycling.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/image.hpp"

namespace colourconv::fb {
namespace {

// The course text's ocean: index 1 blue, 2–5 lighter and lighter blues.
constexpr Rgba8 kBlack{0, 0, 0, 255}, kSea{0, 0, 160, 255};
constexpr Rgba8 kS1{40, 80, 200, 255}, kS2{80, 130, 230, 255}, kS3{140, 180, 245, 255},
    kS4{200, 225, 255, 255};

Palette ocean() {
  return *Palette::make({kBlack, kSea, kS1, kS2, kS3, kS4});
}

std::vector<Rgba8> entries(const Palette& p) {
  return {p.entries().begin(), p.entries().end()};
}

// Worked by hand: spec 2:5:1 moves every wave colour one index up a frame,
// the colour at 5 coming round to 2.
TEST(ColourCycling, TheOceanFramesByHand) {
  const CycleSpec spec = *cycle_spec_by_name("2:5:1");
  const std::vector<std::vector<Rgba8>> expected{
      {kBlack, kSea, kS1, kS2, kS3, kS4},  // frame 0
      {kBlack, kSea, kS4, kS1, kS2, kS3},  // frame 1
      {kBlack, kSea, kS3, kS4, kS1, kS2},  // frame 2
      {kBlack, kSea, kS2, kS3, kS4, kS1},  // frame 3
      {kBlack, kSea, kS1, kS2, kS3, kS4},  // frame 4: round again
  };
  for (std::size_t k = 0; k < expected.size(); ++k) {
    Result<Palette> frame = cycle_frame(ocean(), std::span(&spec, 1), static_cast<std::int64_t>(k));
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(entries(*frame), expected[k]) << "frame " << k;
  }
  // Backwards: 2:5:-1, and frame −1 of 2:5:1, are the same turn the other way.
  const CycleSpec back = *cycle_spec_by_name("2:5:-1");
  const std::vector<Rgba8> one_back{kBlack, kSea, kS2, kS3, kS4, kS1};
  EXPECT_EQ(entries(*cycle_frame(ocean(), std::span(&back, 1), 1)), one_back);
  EXPECT_EQ(entries(*cycle_frame(ocean(), std::span(&spec, 1), -1)), one_back);
  // Two steps a frame: frame 1 is frame 2 of the one-step cycle.
  const CycleSpec two = *cycle_spec_by_name("2:5:2");
  EXPECT_EQ(entries(*cycle_frame(ocean(), std::span(&two, 1), 1)), expected[2]);
}

// The frame buffer's indices never change; the colours shown do.
TEST(ColourCycling, OnlyTheClutChangesNotTheFrameBuffer) {
  Image waves = *Image::make(6, 1, formats::INDEXED8);
  const std::uint8_t indices[6] = {1, 2, 3, 4, 5, 1};
  for (int x = 0; x < 6; ++x) waves.view().row(0)[x] = static_cast<std::byte>(indices[x]);
  const CycleSpec spec{2, 5, 1};
  for (std::int64_t k = 0; k < 4; ++k) {
    Palette frame = *cycle_frame(ocean(), std::span(&spec, 1), k);
    waves.set_palette(frame);
    Image shown = *Image::make(6, 1, formats::RGB888);
    ASSERT_TRUE(convert(std::as_const(waves).view(), shown.view()));
    for (int x = 0; x < 6; ++x) {
      EXPECT_EQ(static_cast<std::uint8_t>(waves.view().row(0)[x]), indices[x]);
      const Rgba8 want = frame[indices[x]];
      const std::byte* p = shown.view().row(0) + 3 * x;
      EXPECT_EQ(static_cast<std::uint8_t>(p[0]), want.r) << "frame " << k << " pixel " << x;
      EXPECT_EQ(static_cast<std::uint8_t>(p[1]), want.g);
      EXPECT_EQ(static_cast<std::uint8_t>(p[2]), want.b);
    }
  }
  // The pixel at x = 1 (index 2) shows S1, S4, S3, S2 in turn.
}

TEST(ColourCycling, RotationWrapsBothWays) {
  const Palette p = ocean();
  for (std::int64_t n = -9; n <= 9; ++n) {
    const Palette a = *rotate_entries(p, 2, 5, n), b = *rotate_entries(p, 2, 5, n + 4);
    EXPECT_EQ(a, b) << n;
    // Entry 2 + k holds what entry 2 + ((k − n) mod 4) held.
    for (std::int64_t k = 0; k < 4; ++k) {
      const std::int64_t from = ((k - n) % 4 + 4) % 4;
      EXPECT_EQ(a[static_cast<std::size_t>(2 + k)], p[static_cast<std::size_t>(2 + from)]);
    }
    EXPECT_EQ(a[0], kBlack);
    EXPECT_EQ(a[1], kSea);
  }
  EXPECT_EQ(*rotate_entries(p, 0, 5, 0), p);
  EXPECT_EQ(*rotate_entries(p, 3, 3, 7), p);  // a range of one
  EXPECT_EQ(entries(*rotate_entries(p, 0, 5, 1)),
            (std::vector<Rgba8>{kS4, kBlack, kSea, kS1, kS2, kS3}));
  // Frames far from 0 do not overflow: the period of 2:5:3 is 4.
  const CycleSpec spec{2, 5, 3};
  const std::int64_t big = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(*cycle_frame(p, std::span(&spec, 1), big),
            *cycle_frame(p, std::span(&spec, 1), big % 4));
  EXPECT_EQ(*cycle_frame(p, std::span(&spec, 1), std::numeric_limits<std::int64_t>::min()),
            *cycle_frame(p, std::span(&spec, 1), 0));
}

TEST(ColourCycling, SeveralRangesApplyInOrder) {
  const std::vector<CycleSpec> specs{{0, 1, 1}, {2, 5, -1}};
  EXPECT_EQ(entries(*cycle_frame(ocean(), specs, 1)),
            (std::vector<Rgba8>{kSea, kBlack, kS2, kS3, kS4, kS1}));
}

TEST(ColourCycling, SpecsAndRangesAreChecked) {
  EXPECT_EQ(*cycle_spec_by_name("2:5:1"), (CycleSpec{2, 5, 1}));
  EXPECT_EQ(*cycle_spec_by_name("2:5"), (CycleSpec{2, 5, 1}));
  EXPECT_EQ(*cycle_spec_by_name("0:255:-3"), (CycleSpec{0, 255, -3}));
  EXPECT_EQ(*cycle_spec_by_name("+2:+5:+2"), (CycleSpec{2, 5, 2}));
  for (const char* bad :
       {"5:2:1", "2:256:1", "a:5:1", "2:5:x", "1:2:3:4", "", "2", "-1:3:1", "2:5:+-1", "+:5"}) {
    Result<CycleSpec> s = cycle_spec_by_name(bad);
    ASSERT_FALSE(s) << bad;
    EXPECT_NE(s.error().message.find("(expected START:END:STEPS"), std::string::npos)
        << s.error().message;
  }
  EXPECT_EQ(cycle_spec_by_name("5:2:1").error().message,
            "cycle '5:2:1': the range is not within 0-255 or START > END (expected "
            "START:END:STEPS, 0 <= START <= END <= 255, e.g. 2:5:1)");
  Result<Palette> beyond = rotate_entries(ocean(), 2, 6, 1);
  ASSERT_FALSE(beyond);
  EXPECT_EQ(beyond.error().message,
            "cannot rotate entries 2 to 6 of a palette of 6 (expected start <= end < the "
            "palette's size)");
  const CycleSpec far{4, 9, 1};
  EXPECT_FALSE(cycle_frame(ocean(), std::span(&far, 1), 1));
}

}  // namespace
}  // namespace colourconv::fb
