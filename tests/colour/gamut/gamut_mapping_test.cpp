// Tests for colour/src/gamut/gamut_mapping.cpp: clip, white and chroma (CSS
// Color 4 §13.2) mapping into an RGB space.
// The properties tested are the contract of gamut_mapping.hpp: colours in
// gamut come back bit for bit, mapped colours are in gamut, white keeps the
// xy direction from the white, chroma keeps OKLCh L and h to within the
// CSS just-noticeable difference.
#include "colourconv/gamut/gamut_mapping.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "colour/printers.hpp"
#include "colourconv/difference/delta_e.hpp"
#include "colourconv/gamut/gamut.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

constexpr GamutMapping kMethods[] = {GamutMapping::clip, GamutMapping::white, GamutMapping::chroma};
// sRGB and Display P3 have OKLab's D65 white; ProPhoto's D50 needs adaptation.
const char* const kSpaces[] = {"srgb", "display-p3", "prophoto"};

RgbSpace space(const char* name) {
  return *rgb_space_by_name(name);
}

bool in_unit_cube(const Vector3& v) {
  for (int i = 0; i < 3; ++i)
    if (!(v[i] >= 0 && v[i] <= 1)) return false;
  return true;
}

// Linear RGB of `to` for a grid of colours of the wider `from` (Rec.2020,
// ProPhoto) and a grid over [−0.5, 1.5]³ in `to` itself: mostly out of gamut.
std::vector<Vector3> wide_colours(const RgbSpace& to) {
  std::vector<Vector3> out;
  for (const char* from : {"rec2020", "prophoto"}) {
    const Matrix3 m = RGB_to_RGB_matrix(space(from), to);
    for (int r = 0; r <= 8; ++r)
      for (int g = 0; g <= 8; ++g)
        for (int b = 0; b <= 8; ++b) out.push_back(m * Vector3{{r / 8.0, g / 8.0, b / 8.0}});
  }
  for (int r = 0; r <= 8; ++r)
    for (int g = 0; g <= 8; ++g)
      for (int b = 0; b <= 8; ++b)
        out.push_back(Vector3{{-0.5 + r / 4.0, -0.5 + g / 4.0, -0.5 + b / 4.0}});
  return out;
}

TEST(GamutMappingByName, KnowsTheThreeMethodsAndNone) {
  EXPECT_EQ(*gamut_mapping_by_name("clip"), GamutMapping::clip);
  EXPECT_EQ(*gamut_mapping_by_name("white"), GamutMapping::white);
  EXPECT_EQ(*gamut_mapping_by_name("CHROMA"), GamutMapping::chroma);
  EXPECT_EQ(*gamut_mapping_by_name("none"), GamutMapping::none);
  const Result<GamutMapping> bad = gamut_mapping_by_name("perceptual");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'perceptual'"), std::string::npos);
  EXPECT_NE(bad.error().message.find("expected clip, white or chroma"), std::string::npos);
  EXPECT_EQ(gamut_mapping_names(), (std::vector<std::string>{"clip", "white", "chroma"}));
  for (const std::string& n : gamut_mapping_names())
    EXPECT_EQ(name_of(*gamut_mapping_by_name(n)), n);
  EXPECT_EQ(name_of(GamutMapping::none), "none");
}

// CSS Color 4 gamut mapping, steps 8 and 9 (constants_issue3.md §6).
TEST(GamutMapping, UsesTheCSSConstants) {
  EXPECT_EQ(kCSSGamutMapJND, 0.02);
  EXPECT_EQ(kCSSGamutMapEpsilon, 0.0001);
}

TEST(GamutMapping, LeavesColoursInGamutUnchangedBitForBit) {
  for (const char* name : kSpaces)
    for (GamutMapping m :
         {GamutMapping::none, GamutMapping::clip, GamutMapping::white, GamutMapping::chroma}) {
      const GamutMapper map(space(name), m);
      for (int r = 0; r <= 10; ++r)
        for (int g = 0; g <= 10; ++g)
          for (int b = 0; b <= 10; ++b) {
            const Vector3 c{{r / 10.0, g / 10.0, b / 10.0 * 0.999}};
            ASSERT_EQ(map(c), c) << name << " " << name_of(m);
          }
      // Within kGamutTolerance of the cube is in gamut too.
      const Vector3 edge{{-0.5 * kGamutTolerance, 1 + 0.5 * kGamutTolerance, 0.25}};
      EXPECT_EQ(map(edge), edge);
    }
}

TEST(GamutMapping, NoneLeavesEverythingUnchanged) {
  const GamutMapper map(sRGB_space(), GamutMapping::none);
  const Vector3 c{{1.5, -0.2, 0.3}};
  EXPECT_EQ(map(c), c);
}

TEST(GamutMapping, PutsEveryColourInGamut) {
  for (const char* name : kSpaces) {
    const RgbSpace s = space(name);
    const std::vector<Vector3> colours = wide_colours(s);
    for (GamutMapping m : kMethods) {
      const GamutMapper map(s, m);
      int moved = 0;
      for (const Vector3& c : colours) {
        const Vector3 out = map(c);
        if (!out_of_gamut(c)) {
          EXPECT_EQ(out, c);
          continue;
        }
        ASSERT_TRUE(in_unit_cube(out))
            << name << " " << name_of(m) << " " << ::testing::PrintToString(c) << " -> "
            << ::testing::PrintToString(out);
        EXPECT_FALSE(out_of_gamut(out));
        moved += out == c ? 0 : 1;
      }
      EXPECT_GT(moved, 100) << name << " " << name_of(m);
    }
  }
}

// The examples of gamut_mapping.hpp; white's 6/13 is worked there by hand.
TEST(GamutMapping, MapsTheDocumentedExample) {
  const Vector3 c{{1.2, 0.5, -0.1}};
  EXPECT_EQ(GamutMapper(sRGB_space(), GamutMapping::clip)(c), (Vector3{{1, 0.5, 0}}));
  const Vector3 w = GamutMapper(sRGB_space(), GamutMapping::white)(c);
  EXPECT_EQ(w[0], 1);
  EXPECT_NEAR(w[1], 6.0 / 13, kDoubleRounding);
  EXPECT_EQ(w[2], 0);
  const Vector3 k = GamutMapper(sRGB_space(), GamutMapping::chroma)(c);
  EXPECT_EQ(k[0], 1);
  EXPECT_NEAR(k[1], 0.5259, test::kTable4Decimals);
  EXPECT_EQ(k[2], 0);
}

// The result's chromaticity lies on the segment from the colour's to the
// white's: (c − W) × (m − W) = 0, (c − W)·(m − W) ≥ 0, |m − W| ≤ |c − W|.
TEST(GamutMappingWhite, KeepsTheDirectionFromTheWhiteInXy) {
  for (const char* name : kSpaces) {
    const RgbSpace s = space(name);
    const Matrix3 M = normalised_primary_matrix(s);
    const GamutMapper map(s, GamutMapping::white);
    int checked = 0;
    for (const Vector3& c : wide_colours(s)) {
      const XYZ in = to_XYZ(M * c);
      if (!(in.Y > 0) || !out_of_gamut(c) || !(in.X + in.Y + in.Z > 0)) continue;
      const xy a = XYZ_to_xy(in, s.white);
      const xy m = XYZ_to_xy(to_XYZ(M * map(c)), s.white);
      const xy& w = s.white;
      const double cx = a.x - w.x, cy = a.y - w.y, mx = m.x - w.x, my = m.y - w.y;
      const double length = std::hypot(cx, cy);
      EXPECT_NEAR((cx * my - cy * mx) / length, 0, test::kGamutWhiteLine)
          << name << " " << ::testing::PrintToString(c);
      EXPECT_GE(cx * mx + cy * my, 0);
      EXPECT_LE(std::hypot(mx, my), length + test::kGamutWhiteLine);
      EXPECT_TRUE(gamut_contains(s, m));
      ++checked;
    }
    EXPECT_GT(checked, 100) << name;
  }
}

// Without the luminance clip Y is kept: Rec.2020's green at a third of its
// luminance fits sRGB once its chromaticity is on the triangle's edge.
TEST(GamutMappingWhite, KeepsTheLuminanceWhenItFits) {
  const RgbSpace& s = sRGB_space();
  const Matrix3 M = normalised_primary_matrix(s);
  const Vector3 c = RGB_to_RGB_matrix(space("rec2020"), s) * Vector3{{0, 1.0 / 3, 0}};
  ASSERT_TRUE(out_of_gamut(c));
  const Vector3 out = GamutMapper(s, GamutMapping::white)(c);
  EXPECT_NEAR((M * out)[1], (M * c)[1], kDoubleRounding);
  EXPECT_EQ(std::min({out[0], out[1], out[2]}), 0);  // on an edge of the triangle
}

TEST(GamutMappingWhite, ClipsTheLuminanceAboveTheWhite) {
  const GamutMapper map(sRGB_space(), GamutMapping::white);
  EXPECT_EQ(map({{1.5, 1.5, 1.5}}), (Vector3{{1, 1, 1}}));
  const Vector3 out = map({{2.0, 1.0, 0.5}});  // in the triangle, too bright
  EXPECT_EQ(out[0], 1);
  EXPECT_NEAR(out[1], 0.5, kDoubleRounding);
  EXPECT_NEAR(out[2], 0.25, kDoubleRounding);
}

TEST(GamutMappingWhite, MapsNoLuminanceToBlack) {
  const GamutMapper map(sRGB_space(), GamutMapping::white);
  EXPECT_EQ(map({{-0.2, -0.1, -0.3}}), (Vector3{{0, 0, 0}}));
  EXPECT_EQ(map({{0.5, -0.5, 0.2}}), (Vector3{{0, 0, 0}}));  // Y < 0
}

// The distance in OKLab from the mapped colour to the line of the origin's
// L and h (the ray C ≥ 0 at hue h): what CSS's local MINDE keeps under JND.
double distance_to_constant_L_h(const OKLab& mapped, const LCh& origin) {
  const double h = origin.h * std::acos(-1.0) / 180;
  const double along = std::max(0.0, mapped.a * std::cos(h) + mapped.b * std::sin(h));
  const double da = mapped.a - along * std::cos(h), db = mapped.b - along * std::sin(h);
  return std::sqrt((mapped.L - origin.L) * (mapped.L - origin.L) + da * da + db * db);
}

TEST(GamutMappingChroma, KeepsLightnessAndHueWithinTheJND) {
  for (const char* name : kSpaces) {
    const RgbSpace s = space(name);
    const GamutMapper map(s, GamutMapping::chroma);
    double worst = 0, worst_L = 0;
    int checked = 0;
    for (const Vector3& c : wide_colours(s)) {
      if (!out_of_gamut(c)) continue;
      const LCh origin = OKLab_to_OKLCh(map.to_OKLab(c));
      if (!(origin.L > 0 && origin.L < 1)) continue;
      const Vector3 out = map(c);
      const OKLab mapped = map.to_OKLab(out);
      const double d = distance_to_constant_L_h(mapped, origin);
      worst = std::max(worst, d);
      worst_L = std::max(worst_L, std::abs(mapped.L - origin.L));
      EXPECT_LE(d, test::kCSSGamutMapResult) << name << " " << ::testing::PrintToString(c);
      ++checked;
    }
    EXPECT_GT(checked, 100);
    EXPECT_LE(worst_L, test::kCSSGamutMapResult);
    std::printf("[chroma %s] %d colours: largest ΔEOK to the constant-L,h ray %.6f, |ΔL| %.6f\n",
                name, checked, worst, worst_L);
  }
}

// 20 000 random colours over [−0.6, 1.6]³ of each space with real primaries.
TEST(GamutMappingChroma, KeepsLightnessAndHueWithinTheJNDOnRandomColours) {
  for (const char* name : {"srgb", "display-p3", "rec2020"}) {
    const GamutMapper map(space(name), GamutMapping::chroma);
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(-0.6, 1.6);
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vector3 c{{u(rng), u(rng), u(rng)}};
      const LCh origin = OKLab_to_OKLCh(map.to_OKLab(c));
      if (!out_of_gamut(c) || !(origin.L > 0 && origin.L < 1)) continue;
      const Vector3 out = map(c);
      ASSERT_TRUE(in_unit_cube(out));
      worst = std::max(worst, distance_to_constant_L_h(map.to_OKLab(out), origin));
    }
    EXPECT_LE(worst, test::kCSSGamutMapResult) << name;
    std::printf("[chroma %s, random] largest ΔEOK to the constant-L,h ray %.7f\n", name, worst);
  }
}

// gamut_mapping.hpp: an imaginary ProPhoto colour (C = 1.04, far beyond the
// spectral locus) whose last bisection step clips with E ≥ JND, as step 19
// as published allows (the input was found by a random search).
TEST(GamutMappingChroma, MayEndBeyondTheJNDForImaginaryColours) {
  const GamutMapper map(space("prophoto"), GamutMapping::chroma);
  const Vector3 c{{0.15599765156053802, -0.09623306277547472, 1.2955073097246985}};
  const LCh origin = OKLab_to_OKLCh(map.to_OKLab(c));
  const Vector3 out = map(c);
  ASSERT_TRUE(in_unit_cube(out));
  const double d = distance_to_constant_L_h(map.to_OKLab(out), origin);
  EXPECT_GT(d, kCSSGamutMapJND);
  EXPECT_LE(d, test::kCSSGamutMapImaginary);
}

// Step 14: when clipping moves the colour by less than JND, chroma is clip.
TEST(GamutMappingChroma, IsTheClipWhenThatIsWithinTheJND) {
  const GamutMapper chroma(sRGB_space(), GamutMapping::chroma);
  const GamutMapper clip(sRGB_space(), GamutMapping::clip);
  const Vector3 c{{1.01, 0.5, 0.5}};
  ASSERT_LT(delta_E_OK(chroma.to_OKLab(c), chroma.to_OKLab(clip(c))), kCSSGamutMapJND);
  EXPECT_EQ(chroma(c), clip(c));
}

// Far out of gamut the bisection runs: the result is less chromatic than
// clipping alone would leave it off its hue line.
TEST(GamutMappingChroma, ReducesChromaOfRec2020Green) {
  const RgbSpace& s = sRGB_space();
  const Vector3 c = RGB_to_RGB_matrix(space("rec2020"), s) * Vector3{{0, 1, 0}};
  const GamutMapper map(s, GamutMapping::chroma);
  const LCh origin = OKLab_to_OKLCh(map.to_OKLab(c));
  const Vector3 out = map(c);
  const LCh mapped = OKLab_to_OKLCh(map.to_OKLab(out));
  EXPECT_TRUE(in_unit_cube(out));
  EXPECT_LT(mapped.C, origin.C);
  EXPECT_LE(distance_to_constant_L_h(map.to_OKLab(out), origin), test::kCSSGamutMapResult);
  const OKLab clipped = map.to_OKLab(GamutMapper(s, GamutMapping::clip)(c));
  EXPECT_GT(distance_to_constant_L_h(clipped, origin), kCSSGamutMapJND);
}

// Steps 3 and 4: L ≥ 1 is the white, L ≤ 0 black, exactly.
TEST(GamutMappingChroma, MapsLightnessBeyondTheEndsToWhiteAndBlack) {
  for (const char* name : kSpaces) {
    const GamutMapper map(space(name), GamutMapping::chroma);
    EXPECT_EQ(map({{1.5, 1.5, 1.5}}), (Vector3{{1, 1, 1}})) << name;
    EXPECT_EQ(map({{1.2, 1.4, 1.1}}), (Vector3{{1, 1, 1}})) << name;
    EXPECT_EQ(map({{-0.2, -0.2, -0.2}}), (Vector3{{0, 0, 0}})) << name;
  }
}

TEST(GamutMappingChroma, OKLabOfTheSpaceRoundTrips) {
  for (const char* name : kSpaces) {
    const GamutMapper map(space(name), GamutMapping::chroma);
    const Vector3 c{{0.2, 0.7, 0.4}};
    const Vector3 back = map.from_OKLab(map.to_OKLab(c));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], c[i], test::kRoundTripDouble) << name;
    const OKLab white = map.to_OKLab({{1, 1, 1}});
    EXPECT_NEAR(white.L, 1, test::kOKLabMatrixDecimals) << name;
    EXPECT_NEAR(white.a, 0, test::kOKLabMatrixDecimals) << name;
    EXPECT_NEAR(white.b, 0, test::kOKLabMatrixDecimals) << name;
  }
}

TEST(GamutMapper, MapsXYZThroughTheSpacesMatrix) {
  const RgbSpace& s = sRGB_space();
  const Matrix3 m = normalised_primary_matrix(space("rec2020"));
  const XYZ green{m[0][1], m[1][1], m[2][1]};
  for (GamutMapping g : kMethods) {
    const GamutMapper map(s, g);
    EXPECT_EQ(map.map_XYZ(green), map(XYZ_to_RGB_matrix(s) * to_vector(green)));
    EXPECT_TRUE(in_unit_cube(map.map_XYZ(green)));
  }
}

// gamut_mapping.hpp: clip follows std::clamp; white and chroma give NaN.
TEST(GamutMapping, NonFiniteInputGivesTheDocumentedResult) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const GamutMapper clip(sRGB_space(), GamutMapping::clip);
  const Vector3 clipped = clip({{inf, -inf, 0.5}});
  EXPECT_EQ(clipped, (Vector3{{1, 0, 0.5}}));
  const Vector3 n = clip({{nan, 0.5, 0.5}});
  EXPECT_TRUE(std::isnan(n[0]));
  EXPECT_EQ(n[1], 0.5);
  EXPECT_TRUE(out_of_gamut(n));
  for (GamutMapping g : {GamutMapping::white, GamutMapping::chroma}) {
    const GamutMapper map(sRGB_space(), g);
    for (const Vector3& c :
         {Vector3{{nan, 0.5, 0.5}}, Vector3{{0.5, inf, 0.5}}, Vector3{{0.5, 0.5, -inf}}}) {
      const Vector3 out = map(c);
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isnan(out[i])) << name_of(g) << " " << i;
    }
  }
}

}  // namespace
}  // namespace colourconv
