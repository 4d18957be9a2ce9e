// Tests for colour/src/rgb_space.cpp: the sRGB space, the normalised primary
// matrix (SMPTE RP 177) and the white-exact XYZ → linear RGB plan.
// Reference values: IEC 61966-2-1:1999 as given by colour-science
// colour/models/rgb/datasets/srgb.py.
#include "colourconv/models/rgb_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "colour/printers.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "colourconv/colorimetry/white_point.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

XYZ white(const char* name) {
  const Result<Illuminant> i = illuminant_by_name(name);
  const Result<XYZ> w = illuminant_white_XYZ(i->spd, cie1931_2deg());
  return *w;
}

std::vector<XYZ> samples() {
  std::vector<XYZ> s;
  for (double X : {0.0, 0.05, 0.3, 0.9})
    for (double Y : {0.0, 0.1, 0.4, 1.0})
      for (double Z : {0.0, 0.2, 0.7, 1.1}) s.push_back({X, Y, Z});
  return s;
}

// constants.md §6: R (0.64, 0.33), G (0.30, 0.60), B (0.15, 0.06), white
// D65 (0.3127, 0.3290).
TEST(SRGBSpace, HasTheIECPrimariesAndWhite) {
  const RgbSpace& s = sRGB_space();
  EXPECT_EQ(s.name, "srgb");
  EXPECT_EQ(s.red, (xy{0.64, 0.33}));
  EXPECT_EQ(s.green, (xy{0.30, 0.60}));
  EXPECT_EQ(s.blue, (xy{0.15, 0.06}));
  EXPECT_EQ(s.white, (xy{0.3127, 0.3290}));
}

// constants.md §6: MATRIX_sRGB_TO_XYZ = [[0.4124, 0.3576, 0.1805],
// [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]], rounded to 4 decimals.
TEST(NormalisedPrimaryMatrix, MatchesTheIECMatrix) {
  const double iec[3][3] = {
      {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
  const Matrix3 m = normalised_primary_matrix(sRGB_space());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(m[i][j], iec[i][j], test::kIECMatrix4Decimals) << i << "," << j;
}

// RGB (1, 1, 1) is the white with Y = 1.
TEST(NormalisedPrimaryMatrix, MapsRGBOneToTheWhite) {
  const Matrix3 m = normalised_primary_matrix(sRGB_space());
  EXPECT_NEAR(m[1][0] + m[1][1] + m[1][2], 1, kDoubleRounding);
  const XYZ w = to_XYZ(m * Vector3{{1, 1, 1}});
  const XYZ expected = xy_to_XYZ(sRGB_space().white);
  EXPECT_NEAR(w.X, expected.X, kDoubleRounding);
  EXPECT_NEAR(w.Y, expected.Y, kDoubleRounding);
  EXPECT_NEAR(w.Z, expected.Z, kDoubleRounding);
}

// Each column is a primary: its chromaticity is the primary's xy.
TEST(NormalisedPrimaryMatrix, ColumnsHaveThePrimariesChromaticities) {
  const Matrix3 m = normalised_primary_matrix(sRGB_space());
  const xy primaries[3] = {sRGB_space().red, sRGB_space().green, sRGB_space().blue};
  for (int j = 0; j < 3; ++j) {
    const xy c = XYZ_to_xy({m[0][j], m[1][j], m[2][j]}, {});
    EXPECT_NEAR(c.x, primaries[j].x, kDoubleRounding) << j;
    EXPECT_NEAR(c.y, primaries[j].y, kDoubleRounding) << j;
  }
}

std::vector<XYZ> source_whites() {
  return {white("D65"), white("D50"), white("A"), white("F2"), xy_to_XYZ(sRGB_space().white)};
}

// The white is exactly (1, 1, 1) after Bradford adaptation.
TEST(XYZToLinearRGB, SourceWhiteIsExactlyOneWithBradford) {
  for (const XYZ& w : source_whites()) {
    const Vector3 rgb = XYZ_to_linear_RGB(sRGB_space(), w)(w);
    EXPECT_EQ(rgb, (Vector3{{1, 1, 1}}));
  }
}

// rgb_space.hpp: "XYZ equal to `source_white` gives exactly (1, 1, 1)",
// whatever the white, for each adaptation method.
TEST(XYZToLinearRGB, SourceWhiteIsExactlyOneWithEveryMethod) {
  for (AdaptationMethod method : {AdaptationMethod::bradford, AdaptationMethod::cat02,
                                  AdaptationMethod::von_kries, AdaptationMethod::xyz_scaling})
    for (const XYZ& w : source_whites()) {
      const Vector3 rgb = XYZ_to_linear_RGB(sRGB_space(), w, method)(w);
      EXPECT_EQ(rgb, (Vector3{{1, 1, 1}})) << name_of(method);
    }
}

// With the space's own white no adaptation happens: RGB = M⁻¹ XYZ.
TEST(XYZToLinearRGB, WithTheSpaceWhiteIsTheInversePrimaryMatrix) {
  const Matrix3 m_inv = inverse(normalised_primary_matrix(sRGB_space()));
  const XYZ_to_linear_RGB to_rgb(sRGB_space(), xy_to_XYZ(sRGB_space().white));
  for (const XYZ& c : samples()) {
    const Vector3 expected = m_inv * to_vector(c);
    const Vector3 rgb = to_rgb(c);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(rgb[i], expected[i], kDoubleRounding) << i;
  }
}

// From another white: the adaptation matrix, then M⁻¹.
TEST(XYZToLinearRGB, FromAnotherWhiteAdaptsThenConverts) {
  const XYZ d50 = white("D50");
  const Matrix3 plan = inverse(normalised_primary_matrix(sRGB_space())) *
                       chromatic_adaptation_matrix(d50, xy_to_XYZ(sRGB_space().white));
  const XYZ_to_linear_RGB to_rgb(sRGB_space(), d50);
  for (const XYZ& c : samples()) {
    const Vector3 expected = plan * to_vector(c);
    const Vector3 rgb = to_rgb(c);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(rgb[i], expected[i], kDoubleRounding) << i;
  }
}

TEST(XYZToLinearRGB, PrimariesAreUnitVectors) {
  const Matrix3 m = normalised_primary_matrix(sRGB_space());
  const XYZ_to_linear_RGB to_rgb(sRGB_space(), xy_to_XYZ(sRGB_space().white));
  for (int j = 0; j < 3; ++j) {
    const Vector3 rgb = to_rgb({m[0][j], m[1][j], m[2][j]});
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(rgb[i], i == j ? 1 : 0, kDoubleRounding) << j << "," << i;
  }
}

// rgb_space.hpp: out of gamut is a component below 0 or above 1 by more
// than kGamutTolerance.
TEST(OutOfGamut, AllowsOnlyTheRoundingTolerance) {
  EXPECT_FALSE(out_of_gamut({{0, 0, 0}}));
  EXPECT_FALSE(out_of_gamut({{1, 1, 1}}));
  EXPECT_FALSE(out_of_gamut({{-0.5 * kGamutTolerance, 0.5, 1 + 0.5 * kGamutTolerance}}));
  EXPECT_TRUE(out_of_gamut({{-2 * kGamutTolerance, 0.5, 0.5}}));
  EXPECT_TRUE(out_of_gamut({{0.5, 1 + 2 * kGamutTolerance, 0.5}}));
  EXPECT_TRUE(out_of_gamut({{0.5, 0.5, -0.1}}));
}

void expect_matrix_near(const Matrix3& a, const Matrix3& b, double tolerance, const char* what) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a[i][j], b[i][j], tolerance) << what << " [" << i << "][" << j << "]";
}

// CSS Color Module Level 4, "Sample code for color conversions"
// (w3c/csswg-drafts@064b9815 css-color-4/conversions.js): RGB → XYZ matrices
// "calculated from first principles from the chromaticity coordinates" with
// D65 = (0.3127, 0.3290), as exact fractions — the same derivation, so they
// agree to double rounding.
TEST(NormalisedPrimaryMatrix, MatchesTheCSSColour4RationalMatrices) {
  const Matrix3 p3{{{{608311.0 / 1250200, 189793.0 / 714400, 198249.0 / 1000160},
                     {35783.0 / 156275, 247089.0 / 357200, 198249.0 / 2500400},
                     {0.0, 32229.0 / 714400, 5220557.0 / 5000800}}}};
  const Matrix3 rec2020{{{{63426534.0 / 99577255, 20160776.0 / 139408157, 47086771.0 / 278816314},
                          {26158966.0 / 99577255, 472592308.0 / 697040785, 8267143.0 / 139408157},
                          {0.0, 19567812.0 / 697040785, 295819943.0 / 278816314}}}};
  const Matrix3 srgb{{{{506752.0 / 1228815, 87881.0 / 245763, 12673.0 / 70218},
                       {87098.0 / 409605, 175762.0 / 245763, 12673.0 / 175545},
                       {7918.0 / 409605, 87881.0 / 737289, 1001167.0 / 1053270}}}};
  const Matrix3 a98{{{{573536.0 / 994567, 263643.0 / 1420810, 187206.0 / 994567},
                      {591459.0 / 1989134, 6239551.0 / 9945670, 374412.0 / 4972835},
                      {53769.0 / 1989134, 351524.0 / 4972835, 4929758.0 / 4972835}}}};
  expect_matrix_near(normalised_primary_matrix(*rgb_space_by_name("display-p3")), p3,
                     kDoubleRounding, "P3");
  expect_matrix_near(normalised_primary_matrix(*rgb_space_by_name("rec2020")), rec2020,
                     kDoubleRounding, "2020");
  expect_matrix_near(normalised_primary_matrix(sRGB_space()), srgb, kDoubleRounding, "sRGB");
  expect_matrix_near(normalised_primary_matrix(*rgb_space_by_name("adobe-rgb")), a98,
                     kDoubleRounding, "a98");
}

// IEC 61966-2-1's XYZ → sRGB matrix (as colour-science quotes it) is the inverse of its *rounded*
// 4-decimal forward matrix, printed to 4 decimals: it differs from the exact inverse of the matrix
// derived from the primaries by up to about 4e-4, so 5e-4.
TEST(NormalisedPrimaryMatrix, InverseMatchesTheIECInverseToItsRounding) {
  const Matrix3 published{
      {{{3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}}}};
  expect_matrix_near(XYZ_to_RGB_matrix(sRGB_space()), published, 5e-4, "IEC inverse");
}

// Adobe RGB (1998) Color Image Encoding §4.3.4 (as colour-science quotes it):
// the normative matrix to 5 decimals, so within half a unit of the 5th.
TEST(NormalisedPrimaryMatrix, MatchesTheAdobeRGBSpecification) {
  const Matrix3 published{
      {{{0.57667, 0.18556, 0.18823}, {0.29734, 0.62736, 0.07529}, {0.02703, 0.07069, 0.99134}}}};
  expect_matrix_near(normalised_primary_matrix(*rgb_space_by_name("adobe-rgb")), published,
                     0.5e-5 + 1e-12, "Adobe RGB");
}

// ROMM RGB (ISO 22028-2), the matrix its specification prints to 4 decimals
// (as colour-science quotes it). The specification derives it with the ICC
// PCS white, XYZ (0.9642, 1, 0.8249) (lcms2.h cmsD50X/Y/Z), whereas our
// prophoto uses the design's D50 (0.3457, 0.3585): built with the ICC white
// the primaries reproduce the published matrix to its 4 decimals.
TEST(NormalisedPrimaryMatrix, MatchesTheROMMSpecificationWithTheICCWhite) {
  const RgbSpace prophoto = *rgb_space_by_name("prophoto");
  const Result<RgbSpace> icc =
      rgb_space_from_primaries("romm-icc", prophoto.red, prophoto.green, prophoto.blue,
                               XYZ_to_xy({0.9642, 1.0, 0.8249}, {}));
  ASSERT_TRUE(icc.ok());
  const Matrix3 published{
      {{{0.7977, 0.1352, 0.0313}, {0.2880, 0.7119, 0.0001}, {0.0, 0.0, 0.8249}}}};
  expect_matrix_near(normalised_primary_matrix(*icc), published, 0.5e-4 + 1e-12, "ROMM");
}

// Every built-in space: M·(1,1,1) is the white with Y = 1, and the inverse
// really is one.
TEST(RgbSpaces, EveryBuiltInMapsRGBWhiteToItsWhite) {
  for (const std::string& name : rgb_space_names()) {
    const RgbSpace s = *rgb_space_by_name(name);
    const Matrix3 M = normalised_primary_matrix(s);
    const Vector3 w = M * Vector3{{1, 1, 1}};
    const XYZ expected = xy_to_XYZ(s.white);
    EXPECT_NEAR(w[0], expected.X, kDoubleRounding) << name;
    EXPECT_NEAR(w[1], 1, kDoubleRounding) << name;
    EXPECT_NEAR(w[2], expected.Z, kDoubleRounding) << name;
    expect_matrix_near(XYZ_to_RGB_matrix(s) * M, Matrix3::identity(), kDoubleRounding,
                       name.c_str());
  }
}

TEST(RgbSpaces, LinearFormsShareThePrimariesWithoutTransfer) {
  const RgbSpace lin = *rgb_space_by_name("srgb-linear");
  EXPECT_TRUE(lin.transfer.is_linear());
  EXPECT_EQ(normalised_primary_matrix(lin), normalised_primary_matrix(sRGB_space()));
  EXPECT_EQ(rgb_space_by_name("Rec2020")->transfer.kind(), TransferKind::BT1886);
  EXPECT_FALSE(rgb_space_by_name("srgb2").ok());
}

// Monitor to monitor: C₂ = M₂⁻¹ M₁ C₁. Same white: no adaptation, and the
// round trip is the identity; different whites: the source white lands on
// the destination white (Bradford).
TEST(RGBToRGB, FoldsTheMatricesAndAdaptsTheWhite) {
  const RgbSpace p3 = *rgb_space_by_name("display-p3");
  const RgbSpace prophoto = *rgb_space_by_name("prophoto");
  expect_matrix_near(RGB_to_RGB_matrix(sRGB_space(), sRGB_space()), Matrix3::identity(),
                     kDoubleRounding, "sRGB→sRGB");
  expect_matrix_near(RGB_to_RGB_matrix(p3, sRGB_space()) * RGB_to_RGB_matrix(sRGB_space(), p3),
                     Matrix3::identity(), kDoubleRounding, "P3 round trip");
  expect_matrix_near(RGB_to_RGB_matrix(sRGB_space(), p3),
                     XYZ_to_RGB_matrix(p3) * normalised_primary_matrix(sRGB_space()),
                     kDoubleRounding, "same white, no adaptation");
  const Vector3 white = RGB_to_RGB_matrix(sRGB_space(), prophoto) * Vector3{{1, 1, 1}};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(white[i], 1, kDoubleRounding) << i;
}

// The course text's real monitor: built from the measured XYZ of each
// phosphor. Feeding it sRGB's own primary columns gives back sRGB.
TEST(RgbSpaces, FromPhosphorXYZ) {
  const Matrix3 M = normalised_primary_matrix(sRGB_space());
  const XYZ r{M[0][0], M[1][0], M[2][0]}, g{M[0][1], M[1][1], M[2][1]},
      b{M[0][2], M[1][2], M[2][2]};
  const Result<RgbSpace> measured = rgb_space_from_phosphor_XYZ("monitor", r, g, b);
  ASSERT_TRUE(measured.ok()) << measured.error().message;
  EXPECT_NEAR(measured->white.x, 0.3127, kDoubleRounding);
  EXPECT_NEAR(measured->white.y, 0.3290, kDoubleRounding);
  expect_matrix_near(normalised_primary_matrix(*measured), M, kDoubleRounding, "monitor");
  EXPECT_FALSE(rgb_space_from_phosphor_XYZ("bad", r, g, {0, 0, 0}).ok());
  EXPECT_FALSE(rgb_space_from_phosphor_XYZ("bad", r, g, {NAN, 1, 1}).ok());
}

TEST(RgbSpaces, DegeneratePrimariesAreRefused) {
  // Collinear primaries.
  EXPECT_FALSE(
      rgb_space_from_primaries("line", {0.2, 0.2}, {0.4, 0.4}, {0.6, 0.6}, {0.3, 0.3}).ok());
  // A white outside the triangle.
  const Result<RgbSpace> outside =
      rgb_space_from_primaries("w", {0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, {0.7, 0.2});
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("outside the primaries' triangle"), std::string::npos);
  // y = 0 or non-finite.
  EXPECT_FALSE(
      rgb_space_from_primaries("y0", {0.64, 0.0}, {0.30, 0.60}, {0.15, 0.06}, kD65_RGB).ok());
  EXPECT_FALSE(
      rgb_space_from_primaries("nan", {NAN, 0.33}, {0.30, 0.60}, {0.15, 0.06}, kD65_RGB).ok());
}

TEST(RgbSpaces, CustomMonitorsByName) {
  const Result<RgbSpace> custom = rgb_space_by_name("rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,srgb");
  ASSERT_TRUE(custom.ok()) << custom.error().message;
  EXPECT_EQ(normalised_primary_matrix(*custom), normalised_primary_matrix(sRGB_space()));
  EXPECT_EQ(custom->transfer.kind(), TransferKind::sRGB);
  const Result<RgbSpace> numeric =
      rgb_space_by_name("rgb:0.64,0.33,0.30,0.60,0.15,0.06,0.3127,0.3290,2.2");
  ASSERT_TRUE(numeric.ok()) << numeric.error().message;
  EXPECT_EQ(numeric->white, kD65_RGB);
  EXPECT_EQ(numeric->transfer.gamma(), 2.2);
  EXPECT_TRUE(rgb_space_by_name("rgb:0.64,0.33,0.30,0.60,0.15,0.06,D50")->transfer.is_linear());
  for (const char* bad :
       {"rgb:0.64,0.33,0.30,0.60,0.15,0.06", "rgb:0.64,0.33,0.30,0.60,0.15,x,D65",
        "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D66", "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,0",
        "rgb:0.2,0.2,0.4,0.4,0.6,0.6,D65", "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,srgb,1"}) {
    const Result<RgbSpace> r = rgb_space_by_name(bad);
    EXPECT_FALSE(r.ok()) << bad;
    if (r.ok()) continue;
    EXPECT_NE(r.error().message.find("expected rgb:"), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace colourconv
