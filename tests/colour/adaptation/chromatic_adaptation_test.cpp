// Tests for colour/src/adaptation.cpp: von Kries-type chromatic adaptation.
// The cone-response matrices are those of colour-science
// colour/adaptation/datasets/cat.py (Bradford also as in Little CMS 2's
// cmswtpnt.c).
#include "colourconv/adaptation/chromatic_adaptation.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "colour/printers.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

constexpr AdaptationMethod kMethods[] = {AdaptationMethod::bradford, AdaptationMethod::cat02,
                                         AdaptationMethod::von_kries,
                                         AdaptationMethod::xyz_scaling};

XYZ white(const char* name) {
  const Result<Illuminant> i = illuminant_by_name(name);
  const Result<XYZ> w = illuminant_white_XYZ(i->spd, cie1931_2deg());
  return *w;
}

std::vector<XYZ> whites() {
  return {white("D65"),
          white("D50"),
          white("A"),
          white("F11"),
          xy_to_XYZ({0.3127, 0.3290}),
          xy_to_XYZ({1.0 / 3, 1.0 / 3})};
}

void expect_matrix_near(const Matrix3& a, const Matrix3& b, double tolerance) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a[i][j], b[i][j], tolerance) << i << "," << j;
}

// constants.md §5, Bradford (Lam 1985 via Lindbloom/Fairchild).
TEST(ConeResponseMatrix, BradfordIsThePublishedMatrix) {
  const Matrix3 expected{{{{0.8951000, 0.2664000, -0.1614000},
                           {-0.7502000, 1.7135000, 0.0367000},
                           {0.0389000, -0.0685000, 1.0296000}}}};
  EXPECT_EQ(cone_response_matrix(AdaptationMethod::bradford), expected);
}

// constants.md §5, CAT02 (CIECAM02).
TEST(ConeResponseMatrix, CAT02IsThePublishedMatrix) {
  const Matrix3 expected{{{{0.7328, 0.4296, -0.1624},  //
                           {-0.7036, 1.6975, 0.0061},
                           {0.0030, 0.0136, 0.9834}}}};
  EXPECT_EQ(cone_response_matrix(AdaptationMethod::cat02), expected);
}

// constants.md §5, von Kries (colour-science CAT_VON_KRIES).
TEST(ConeResponseMatrix, VonKriesIsThePublishedMatrix) {
  const Matrix3 expected{{{{0.4002400, 0.7076000, -0.0808100},
                           {-0.2263000, 1.1653200, 0.0457000},
                           {0.0000000, 0.0000000, 0.9182200}}}};
  EXPECT_EQ(cone_response_matrix(AdaptationMethod::von_kries), expected);
}

TEST(ConeResponseMatrix, XYZScalingIsTheIdentity) {
  EXPECT_EQ(cone_response_matrix(AdaptationMethod::xyz_scaling), Matrix3::identity());
}

TEST(ChromaticAdaptationMatrix, MapsTheSourceWhiteToTheDestinationWhite) {
  for (AdaptationMethod method : kMethods)
    for (const XYZ& from : whites())
      for (const XYZ& to : whites()) {
        const XYZ mapped = to_XYZ(chromatic_adaptation_matrix(from, to, method) * to_vector(from));
        EXPECT_NEAR(mapped.X, to.X, kDoubleRounding) << name_of(method);
        EXPECT_NEAR(mapped.Y, to.Y, kDoubleRounding) << name_of(method);
        EXPECT_NEAR(mapped.Z, to.Z, kDoubleRounding) << name_of(method);
      }
}

TEST(ChromaticAdaptationMatrix, IsTheIdentityWhenTheWhitesAreEqual) {
  for (AdaptationMethod method : kMethods)
    for (const XYZ& w : whites())
      expect_matrix_near(chromatic_adaptation_matrix(w, w, method), Matrix3::identity(),
                         kDoubleRounding);
}

TEST(ChromaticAdaptationMatrix, ReverseAdaptationIsTheInverse) {
  const XYZ d65 = white("D65"), a = white("A");
  for (AdaptationMethod method : kMethods)
    expect_matrix_near(
        chromatic_adaptation_matrix(a, d65, method) * chromatic_adaptation_matrix(d65, a, method),
        Matrix3::identity(), kDoubleRounding);
}

// adaptation.hpp: M = C⁻¹ · diag(C·W_destination / C·W_source) · C, so
// C·M·C⁻¹ is that diagonal.
TEST(ChromaticAdaptationMatrix, IsDiagonalInConeSpace) {
  const XYZ d65 = white("D65"), d50 = white("D50");
  for (AdaptationMethod method : kMethods) {
    const Matrix3& C = cone_response_matrix(method);
    const Vector3 s = C * to_vector(d65), d = C * to_vector(d50);
    const Matrix3 cone = C * chromatic_adaptation_matrix(d65, d50, method) * inverse(C);
    expect_matrix_near(cone, Matrix3::diagonal({{d[0] / s[0], d[1] / s[1], d[2] / s[2]}}),
                       kDoubleRounding);
  }
}

TEST(AdaptationMethodByName, AcceptsTheDocumentedNames) {
  const struct {
    const char* name;
    AdaptationMethod method;
  } names[] = {
      {"bradford", AdaptationMethod::bradford},   {"Bradford", AdaptationMethod::bradford},
      {"CAT02", AdaptationMethod::cat02},         {"cat02", AdaptationMethod::cat02},
      {"von-kries", AdaptationMethod::von_kries}, {"vonkries", AdaptationMethod::von_kries},
      {"Von-Kries", AdaptationMethod::von_kries}, {"xyz-scaling", AdaptationMethod::xyz_scaling},
      {"xyz", AdaptationMethod::xyz_scaling},     {"XYZ", AdaptationMethod::xyz_scaling}};
  for (const auto& n : names) {
    const Result<AdaptationMethod> m = adaptation_method_by_name(n.name);
    ASSERT_TRUE(m.ok()) << n.name;
    EXPECT_EQ(*m, n.method) << n.name;
  }
}

TEST(AdaptationMethodByName, UnknownNameIsAnErrorNamingIt) {
  for (const char* name : {"cat16", "", "brad"}) {
    const Result<AdaptationMethod> m = adaptation_method_by_name(name);
    ASSERT_FALSE(m.ok()) << name;
    EXPECT_NE(m.error().message.find(std::string("'") + name + "'"), std::string::npos)
        << m.error().message;
    EXPECT_NE(m.error().message.find("expected"), std::string::npos) << m.error().message;
  }
}

TEST(AdaptationMethodNames, RoundTripThroughNameOf) {
  const std::vector<std::string> names = adaptation_method_names();
  EXPECT_EQ(names, (std::vector<std::string>{"bradford", "cat02", "von-kries", "xyz-scaling"}));
  for (AdaptationMethod method : kMethods) {
    const Result<AdaptationMethod> back = adaptation_method_by_name(name_of(method));
    ASSERT_TRUE(back.ok()) << name_of(method);
    EXPECT_EQ(*back, method);
  }
}

// The Bradford D65 → D50 matrix as published by Bruce Lindbloom (widely
// copied), 7 decimals. It uses the ASTM
// E308 whites D65 = (0.95047, 1, 1.08883) and D50 = (0.96422, 1, 0.82521),
// so those are the whites compared here (with the 4-decimal xy whites the
// first entry would be 1.04793 instead).
TEST(ChromaticAdaptation, BradfordD65ToD50MatchesLindbloomsMatrix) {
  const Matrix3 published{{{{1.0478112, 0.0228866, -0.0501270},
                            {0.0295424, 0.9904844, -0.0170491},
                            {-0.0092345, 0.0150436, 0.7521316}}}};
  const Matrix3 m = chromatic_adaptation_matrix({0.95047, 1, 1.08883}, {0.96422, 1, 0.82521},
                                                AdaptationMethod::bradford);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m[i][j], published[i][j], 0.5e-7 + 1e-12) << i << j;
}

// CSS Color 4 (conversions.js @064b9815), from the 4-decimal xy whites
// D65 (0.3127, 0.3290) → D50 (0.3457, 0.3585), to 64-bit precision.
TEST(ChromaticAdaptation, BradfordD65ToD50MatchesCSSColour4) {
  const Matrix3 published{{{{1.0479297925449969, 0.022946870601609652, -0.05019226628920524},
                            {0.02962780877005599, 0.9904344267538799, -0.017073799063418826},
                            {-0.009243040646204504, 0.015055191490298152, 0.7518742814281371}}}};
  const Matrix3 m = chromatic_adaptation_matrix(
      xy_to_XYZ({0.3127, 0.3290}), xy_to_XYZ({0.3457, 0.3585}), AdaptationMethod::bradford);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(m[i][j], published[i][j], 1e-12) << i << j;
}

}  // namespace
}  // namespace colourconv
