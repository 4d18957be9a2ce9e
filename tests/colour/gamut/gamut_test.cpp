// Tests for colour/src/gamut/gamut.cpp: gamut triangles in xy and u'v',
// contains(), areas, coverage by polygon clipping and the area ratio, and
// the out-of-gamut test of a colour.
// Reference values: the primaries of the built-in spaces
// (colour-science datasets citing IEC 61966-2-1, ITU-R BT.2020-2, Apple
// Display P3, Adobe RGB (1998), ITU-R BT.470-6); every area below is
// computed here from those primaries by hand, not by the library.
#include "colourconv/gamut/gamut.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "colour/printers.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

RgbSpace space(const char* name) {
  return *rgb_space_by_name(name);
}

struct Primaries {
  const char* name;
  double xr, yr, xg, yg, xb, yb;
};
// constants_issue3.md §3, the table of primaries.
constexpr Primaries kPrimaries[] = {
    {"srgb", 0.6400, 0.3300, 0.3000, 0.6000, 0.1500, 0.0600},
    {"rec2020", 0.7080, 0.2920, 0.1700, 0.7970, 0.1310, 0.0460},
    {"display-p3", 0.6800, 0.3200, 0.2650, 0.6900, 0.1500, 0.0600},
    {"adobe-rgb", 0.6400, 0.3300, 0.2100, 0.7100, 0.1500, 0.0600},
    {"prophoto", 0.7347, 0.2653, 0.1596, 0.8404, 0.0366, 0.0001},
    {"ntsc1953", 0.6700, 0.3300, 0.2100, 0.7100, 0.1400, 0.0800},
};

// The shoelace formula written out for three vertices.
double shoelace(double x1, double y1, double x2, double y2, double x3, double y3) {
  return 0.5 * std::abs(x1 * (y2 - y3) + x2 * (y3 - y1) + x3 * (y1 - y2));
}

// CIE 15:2018 §8.1 in terms of x, y: u' = 4x / (−2x + 12y + 3), v' = 9y / (−2x + 12y + 3).
double u_prime(double x, double y) {
  return 4 * x / (-2 * x + 12 * y + 3);
}
double v_prime(double x, double y) {
  return 9 * y / (-2 * x + 12 * y + 3);
}

TEST(GamutTriangle, IsThePrimariesInXyAndInUvPrime) {
  for (const Primaries& p : kPrimaries) {
    const RgbSpace s = space(p.name);
    const auto t = gamut_triangle_xy(s);
    EXPECT_EQ(t[0], (xy{p.xr, p.yr})) << p.name;
    EXPECT_EQ(t[1], (xy{p.xg, p.yg})) << p.name;
    EXPECT_EQ(t[2], (xy{p.xb, p.yb})) << p.name;
    const auto u = gamut_triangle_uv_prime(s);
    const double x[3] = {p.xr, p.xg, p.xb}, y[3] = {p.yr, p.yg, p.yb};
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(u[i].u, u_prime(x[i], y[i]), kDoubleRounding) << p.name << " " << i;
      EXPECT_NEAR(u[i].v, v_prime(x[i], y[i]), kDoubleRounding) << p.name << " " << i;
    }
  }
}

// The worked example of gamut.hpp, on paper: ½ |0.64·0.54 − 0.30·0.27 − 0.15·0.27| = 0.11205.
TEST(GamutArea, OfSRGBInXyIsTheDocumentedExample) {
  EXPECT_NEAR(gamut_area(sRGB_space(), ChromaticityDiagram::xy), 0.11205, kDoubleRounding);
}

TEST(GamutArea, IsTheShoelaceAreaOfThePublishedPrimaries) {
  for (const Primaries& p : kPrimaries) {
    const RgbSpace s = space(p.name);
    EXPECT_NEAR(gamut_area(s, ChromaticityDiagram::xy),
                shoelace(p.xr, p.yr, p.xg, p.yg, p.xb, p.yb), kDoubleRounding)
        << p.name;
    EXPECT_NEAR(gamut_area(s, ChromaticityDiagram::uv_prime),
                shoelace(u_prime(p.xr, p.yr), v_prime(p.xr, p.yr), u_prime(p.xg, p.yg),
                         v_prime(p.xg, p.yg), u_prime(p.xb, p.yb), v_prime(p.xb, p.yb)),
                kDoubleRounding)
        << p.name;
  }
}

TEST(GamutArea, RatioIsTheQuotientOfTheAreas) {
  // Rec.2020 against NTSC 1953, both from the published primaries.
  const Primaries& r = kPrimaries[1];
  const Primaries& n = kPrimaries[5];
  const double expected =
      shoelace(r.xr, r.yr, r.xg, r.yg, r.xb, r.yb) / shoelace(n.xr, n.yr, n.xg, n.yg, n.xb, n.yb);
  EXPECT_NEAR(gamut_area_ratio(space("rec2020"), space("ntsc1953"), ChromaticityDiagram::xy),
              expected, kDoubleRounding);
}

TEST(GamutCoverage, OfEverySpaceByItselfIsOne) {
  for (const Primaries& p : kPrimaries)
    for (ChromaticityDiagram d : {ChromaticityDiagram::xy, ChromaticityDiagram::uv_prime}) {
      EXPECT_NEAR(gamut_coverage(space(p.name), space(p.name), d), 1, kDoubleRounding)
          << p.name << " " << name_of(d);
      EXPECT_NEAR(gamut_area_ratio(space(p.name), space(p.name), d), 1, kDoubleRounding);
    }
}

// sRGB's triangle lies inside Rec.2020's: Rec.2020 covers all of it, and
// sRGB covers of Rec.2020 exactly its share of the area.
TEST(GamutCoverage, Rec2020CoversAllOfSRGB) {
  const RgbSpace srgb = sRGB_space(), rec2020 = space("rec2020");
  for (ChromaticityDiagram d : {ChromaticityDiagram::xy, ChromaticityDiagram::uv_prime}) {
    EXPECT_NEAR(gamut_coverage(rec2020, srgb, d), 1, kDoubleRounding) << name_of(d);
    EXPECT_NEAR(gamut_coverage(srgb, rec2020, d), gamut_area_ratio(srgb, rec2020, d),
                kDoubleRounding)
        << name_of(d);
    EXPECT_LT(gamut_coverage(srgb, rec2020, d), 1);
  }
  const Primaries& s = kPrimaries[0];
  const Primaries& r = kPrimaries[1];
  EXPECT_NEAR(
      gamut_coverage(srgb, rec2020, ChromaticityDiagram::xy),
      shoelace(s.xr, s.yr, s.xg, s.yg, s.xb, s.yb) / shoelace(r.xr, r.yr, r.xg, r.yg, r.xb, r.yb),
      kDoubleRounding);
}

// Display P3 contains sRGB (they share the blue primary): P3 covers all of
// sRGB, sRGB covers of P3 its area ratio; coverage never exceeds the ratio.
TEST(GamutCoverage, DisplayP3AndSRGBAreConsistentWithTheRatio) {
  const RgbSpace srgb = sRGB_space(), p3 = space("display-p3");
  for (ChromaticityDiagram d : {ChromaticityDiagram::xy, ChromaticityDiagram::uv_prime}) {
    EXPECT_NEAR(gamut_coverage(p3, srgb, d), 1, kDoubleRounding) << name_of(d);
    EXPECT_GT(gamut_area_ratio(p3, srgb, d), 1) << name_of(d);
    EXPECT_NEAR(gamut_coverage(srgb, p3, d), gamut_area_ratio(srgb, p3, d), kDoubleRounding)
        << name_of(d);
  }
}

// area(A ∩ B) ≤ area(A), so coverage(A of B) ≤ ratio(A to B), and the
// intersection is the same seen from either side.
TEST(GamutCoverage, NeverExceedsTheAreaRatioAndIsSymmetricInTheIntersection) {
  for (const Primaries& a : kPrimaries)
    for (const Primaries& b : kPrimaries)
      for (ChromaticityDiagram d : {ChromaticityDiagram::xy, ChromaticityDiagram::uv_prime}) {
        const RgbSpace A = space(a.name), B = space(b.name);
        const double ab = gamut_coverage(A, B, d), ba = gamut_coverage(B, A, d);
        EXPECT_GE(ab, 0);
        EXPECT_LE(ab, 1 + kDoubleRounding);
        EXPECT_LE(ab, gamut_area_ratio(A, B, d) + kDoubleRounding) << a.name << " " << b.name;
        EXPECT_NEAR(ab * gamut_area(B, d), ba * gamut_area(A, d), kDoubleRounding)
            << a.name << " " << b.name << " " << name_of(d);
      }
}

// Adobe RGB's green is outside P3 and P3's red outside Adobe RGB: each
// covers only part of the other.
TEST(GamutCoverage, OfOverlappingGamutsIsBelowOneBothWays) {
  const RgbSpace adobe = space("adobe-rgb"), p3 = space("display-p3");
  EXPECT_FALSE(gamut_contains(p3, adobe.green));
  EXPECT_FALSE(gamut_contains(adobe, p3.red));
  for (ChromaticityDiagram d : {ChromaticityDiagram::xy, ChromaticityDiagram::uv_prime}) {
    EXPECT_LT(gamut_coverage(adobe, p3, d), 1);
    EXPECT_LT(gamut_coverage(p3, adobe, d), 1);
    EXPECT_LT(gamut_coverage(adobe, p3, d), gamut_area_ratio(adobe, p3, d));
  }
}

// On paper: T1 = (0,0), (6,0), (3,6) (edges y = 0, y = 2x, y = 12 − 2x) and
// T2 = (0,4), (6,4), (3,−2) (edges y = 4, y = 4 − 2x, y = 2x − 8) make a
// star; their intersection is the hexagon (2,0), (4,0), (5,2), (4,4), (2,4),
// (1,2), whose area is T1's 18 less three corner triangles of 2: 12.
TEST(GamutClipPolygon, TwoTrianglesMakeTheHexagonComputedOnPaper) {
  const std::vector<Point2> t1 = {{0, 0}, {6, 0}, {3, 6}};
  const std::vector<Point2> t2 = {{0, 4}, {6, 4}, {3, -2}};
  const std::vector<Point2> hexagon = {{2, 0}, {4, 0}, {5, 2}, {4, 4}, {2, 4}, {1, 2}};
  EXPECT_EQ(polygon_area(hexagon), 12);
  for (const auto& [subject, clip] : {std::pair{t1, t2}, std::pair{t2, t1}}) {
    for (bool reversed : {false, true}) {
      std::vector<Point2> c = clip;
      if (reversed) std::reverse(c.begin(), c.end());
      const std::vector<Point2> result = clip_polygon(subject, c);
      EXPECT_NEAR(polygon_area(result), 12, kDoubleRounding);
      ASSERT_EQ(result.size(), 6u);
      for (const Point2& v : hexagon) {
        bool found = false;
        for (const Point2& r : result)
          found = found ||
                  (std::abs(r.x - v.x) < kDoubleRounding && std::abs(r.y - v.y) < kDoubleRounding);
        EXPECT_TRUE(found) << v.x << "," << v.y;
      }
    }
  }
}

// The example of gamut.hpp: the triangle (0,0), (2,0), (0,2) holds the unit square.
TEST(GamutClipPolygon, AContainedClipIsItself) {
  const std::vector<Point2> triangle = {{0, 0}, {2, 0}, {0, 2}};
  const std::vector<Point2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(polygon_area(clip_polygon(triangle, square)), 1, kDoubleRounding);
  EXPECT_NEAR(polygon_area(clip_polygon(square, triangle)), 1, kDoubleRounding);
}

TEST(GamutClipPolygon, DisjointOrDegenerateGivesNoArea) {
  const std::vector<Point2> a = {{0, 0}, {1, 0}, {0, 1}};
  const std::vector<Point2> b = {{2, 2}, {3, 2}, {2, 3}};
  EXPECT_EQ(polygon_area(clip_polygon(a, b)), 0);
  const std::vector<Point2> line = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_TRUE(clip_polygon(a, line).empty());
  EXPECT_EQ(polygon_area(line), 0);
  EXPECT_EQ(polygon_area(std::vector<Point2>{{0, 0}, {1, 1}}), 0);
}

TEST(GamutPolygonArea, IsTheSameForEitherWinding) {
  const std::vector<Point2> ccw = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
  const std::vector<Point2> cw = {{0.15, 0.06}, {0.30, 0.60}, {0.64, 0.33}};
  EXPECT_EQ(polygon_area(ccw), polygon_area(cw));
  EXPECT_NEAR(polygon_area(ccw), 0.11205, kDoubleRounding);
}

TEST(GamutContains, VerticesEdgesAndTheWhiteAreInside) {
  for (const Primaries& p : kPrimaries) {
    const RgbSpace s = space(p.name);
    const xy v[3] = {{p.xr, p.yr}, {p.xg, p.yg}, {p.xb, p.yb}};
    EXPECT_TRUE(gamut_contains(s, s.white)) << p.name;
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(gamut_contains(s, v[i])) << p.name << " vertex " << i;
      const xy& a = v[i];
      const xy& b = v[(i + 1) % 3];
      for (double t : {0.001, 0.25, 0.5, 0.9, 0.999}) {
        const xy on{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        EXPECT_TRUE(gamut_contains(s, on)) << p.name << " edge " << i << " t " << t;
        // 1e-6 outward along the edge's normal (away from the opposite vertex).
        const xy& c = v[(i + 2) % 3];
        double nx = -(b.y - a.y), ny = b.x - a.x;
        const double len = std::hypot(nx, ny);
        nx /= len, ny /= len;
        if (nx * (c.x - on.x) + ny * (c.y - on.y) > 0) nx = -nx, ny = -ny;
        EXPECT_FALSE(gamut_contains(s, {on.x + 1e-6 * nx, on.y + 1e-6 * ny}))
            << p.name << " edge " << i << " t " << t;
        EXPECT_TRUE(gamut_contains(s, {on.x - 1e-6 * nx, on.y - 1e-6 * ny}));
      }
    }
  }
}

TEST(GamutContains, OutsidePointsAndNonFiniteAreNot) {
  const RgbSpace& s = sRGB_space();
  EXPECT_FALSE(gamut_contains(s, {0.708, 0.292}));  // Rec.2020 red
  EXPECT_FALSE(gamut_contains(s, {0.17, 0.797}));   // Rec.2020 green
  EXPECT_FALSE(gamut_contains(s, {0.0, 0.0}));
  EXPECT_FALSE(gamut_contains(s, {0.9, 0.9}));
  EXPECT_TRUE(gamut_contains(space("rec2020"), s.green));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(gamut_contains(s, {nan, 0.3}));
  EXPECT_FALSE(gamut_contains(s, {0.3, inf}));
}

TEST(GamutContains, WorksForEitherWindingOfThePrimaries) {
  RgbSpace reversed = sRGB_space();
  std::swap(reversed.red, reversed.blue);
  EXPECT_TRUE(gamut_contains(reversed, reversed.white));
  EXPECT_TRUE(gamut_contains(reversed, {0.64, 0.33}));
  EXPECT_FALSE(gamut_contains(reversed, {0.708, 0.292}));
}

// The examples of gamut.hpp.
TEST(GamutOutOfGamut, OfTheWhiteIsFalseAndOfRec2020GreenInSRGBTrue) {
  const RgbSpace& s = sRGB_space();
  EXPECT_FALSE(out_of_gamut(s, xy_to_XYZ({0.3127, 0.3290})));
  const Matrix3 m = normalised_primary_matrix(space("rec2020"));
  const XYZ green{m[0][1], m[1][1], m[2][1]};
  EXPECT_TRUE(out_of_gamut(s, green));
  EXPECT_FALSE(out_of_gamut(space("rec2020"), green));
  // sRGB's green is inside Rec.2020.
  const Matrix3 ms = normalised_primary_matrix(s);
  EXPECT_FALSE(out_of_gamut(space("rec2020"), XYZ{ms[0][1], ms[1][1], ms[2][1]}));
}

TEST(GamutOutOfGamut, CountsLuminanceAndAdaptsTheWhite) {
  const RgbSpace& s = sRGB_space();
  EXPECT_TRUE(out_of_gamut(s, xy_to_XYZ(s.white, 1.5)));   // brighter than the white
  EXPECT_FALSE(out_of_gamut(s, xy_to_XYZ(s.white, 0.5)));  // grey
  // The D50 white relative to D50 is the white of any space after adaptation.
  const xy d50{0.3457, 0.3585};
  EXPECT_FALSE(out_of_gamut(s, xy_to_XYZ(d50), d50));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(out_of_gamut(s, XYZ{nan, 0.5, 0.5}));
}

TEST(GamutChromaticityDiagram, NamesAreTheKeyLabels) {
  EXPECT_EQ(name_of(ChromaticityDiagram::xy), "xy");
  EXPECT_EQ(name_of(ChromaticityDiagram::uv_prime), "uv_prime");
}

}  // namespace
}  // namespace colourconv
