#include "colourconv/fb/io/icc_profile.hpp"

#include <gtest/gtest.h>
#include <lcms2.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/colorimetry/chromaticity.hpp"
#include "framebuffer/io/io_test_support.hpp"

namespace colourconv::fb {
namespace {

RgbSpace space(const char* name) {
  Result<RgbSpace> s = rgb_space_by_name(name);
  EXPECT_TRUE(s) << name;
  return *s;
}

void expect_near(const xy& a, const xy& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
}

std::vector<std::byte> save(cmsHPROFILE h) {
  cmsUInt32Number n = 0;
  EXPECT_TRUE(cmsSaveProfileToMem(h, nullptr, &n));
  std::vector<std::byte> bytes(n);
  EXPECT_TRUE(cmsSaveProfileToMem(h, bytes.data(), &n));
  cmsCloseProfile(h);
  return bytes;
}

TEST(IccProfile, EveryBuiltInSpaceRoundTripsToItself) {
  for (const char* name :
       {"srgb", "display-p3", "adobe-rgb", "rec709", "rec2020", "prophoto", "srgb-linear",
        "display-p3-linear", "rec2020-linear", "prophoto-linear", "cie-rgb", "ntsc1953"}) {
    SCOPED_TRACE(name);
    const RgbSpace s = space(name);
    Result<std::vector<std::byte>> icc = icc_profile_from_space(s);
    ASSERT_TRUE(icc) << icc.error().message;
    Result<IccReading> r = space_from_icc(*icc);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->space.name, s.name);
    EXPECT_TRUE(r->builtin);
    EXPECT_TRUE(r->matrix_shaper);
    EXPECT_EQ(r->description, s.name);
    // What the profile itself holds, before matching: its precision.
    expect_near(r->red, s.red, test::kIccChromaticity);
    expect_near(r->green, s.green, test::kIccChromaticity);
    expect_near(r->blue, s.blue, test::kIccChromaticity);
    expect_near(r->white, s.white, test::kIccChromaticity);
    EXPECT_EQ(r->space.red, s.red);  // matched: the built-in's values exactly
    EXPECT_EQ(r->space.transfer, s.transfer);
    EXPECT_TRUE(r->notes.empty()) << r->notes.front();
  }
}

// The same space gives the same bytes on every call: the creation date in
// the header (ICC.1:2010 §7.2.1, bytes 24–35) is the fixed 2000-01-01
// 00:00:00 that lcms2 reads back, not the time of writing.
TEST(IccProfile, AWrittenProfileHasAFixedDate) {
  const RgbSpace p3 = *rgb_space_by_name("display-p3");
  Result<std::vector<std::byte>> a = icc_profile_from_space(p3);
  ASSERT_TRUE(a);
  cmsHPROFILE h = cmsOpenProfileFromMem(a->data(), static_cast<cmsUInt32Number>(a->size()));
  ASSERT_NE(h, nullptr);
  struct tm when {};
  ASSERT_TRUE(cmsGetHeaderCreationDateTime(h, &when));
  cmsCloseProfile(h);
  EXPECT_EQ(when.tm_year, 100);  // years since 1900
  EXPECT_EQ(when.tm_mon, 0);
  EXPECT_EQ(when.tm_mday, 1);
  EXPECT_EQ(when.tm_hour + when.tm_min + when.tm_sec, 0);
}

TEST(IccProfile, TabulatedAndParametricCurvesComeBackAsTheirTransferFunctions) {
  for (const char* transfer : {"pq", "hlg", "lstar", "rec709-oetf", "rec2020-oetf", "gamma:1.8",
                               "gamma:2.6", "prophoto"}) {
    SCOPED_TRACE(transfer);
    const RgbSpace s =
        space((std::string("rgb:0.7,0.29,0.18,0.74,0.13,0.05,D65,") + transfer).c_str());
    Result<std::vector<std::byte>> icc = icc_profile_from_space(s);
    ASSERT_TRUE(icc) << icc.error().message;
    Result<IccReading> r = space_from_icc(*icc);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->space.transfer, s.transfer) << r->space.transfer.name();
    EXPECT_FALSE(r->builtin);
    expect_near(r->space.red, s.red, test::kIccChromaticity);
  }
}

// Independent makers: lcms2's own sRGB profile is read as srgb.
TEST(IccProfile, LittleCmsOwnSrgbProfileIsSrgb) {
  Result<IccReading> r = space_from_icc(save(cmsCreate_sRGBProfile()));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->space.name, "srgb");
  expect_near(r->white, {0.3127, 0.3290}, test::kIccChromaticity);
}

cmsHPROFILE open(const std::vector<std::byte>& bytes) {
  return cmsOpenProfileFromMem(bytes.data(), static_cast<cmsUInt32Number>(bytes.size()));
}

cmsCIEXYZ cms(const XYZ& c) {
  return {c.X, c.Y, c.Z};
}

// Profiles made by others: Ghostscript's (Debian libgs-common), where
// installed. Each is the built-in space it was made for.
TEST(IccProfile, GhostscriptProfilesAreTheSpacesTheyName) {
  const std::filesystem::path folder = "/usr/share/color/icc/ghostscript";
  if (!std::filesystem::exists(folder / "srgb.icc"))
    GTEST_SKIP() << "Ghostscript's ICC profiles are not installed (libgs-common)";
  auto load = [&](const char* name) {
    std::ifstream in(folder / name, std::ios::binary);
    const std::vector<char> c((std::istreambuf_iterator<char>(in)), {});
    std::vector<std::byte> b(c.size());
    std::memcpy(b.data(), c.data(), c.size());
    return b;
  };
  for (const auto& [file, expected] : {std::pair{"srgb.icc", "srgb"},
                                       {"a98.icc", "adobe-rgb"},
                                       {"rommrgb.icc", "prophoto"},
                                       {"scrgb.icc", "srgb-linear"}}) {
    SCOPED_TRACE(file);
    Result<IccReading> r = space_from_icc(load(file));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->space.name, expected);
    EXPECT_TRUE(r->notes.empty()) << r->notes.front();
  }
  Result<IccReading> cmyk = space_from_icc(load("default_cmyk.icc"));
  ASSERT_FALSE(cmyk);
  EXPECT_NE(cmyk.error().message.find("is for CMYK data"), std::string::npos);
}

// A v2 profile without 'chad': colorants adapted to D50 (Bradford), the
// native white in 'wtpt' — how v2 display profiles were written; and one
// whose colorants are not adapted at all (they sum to its white).
TEST(IccProfile, VersionTwoProfilesWithoutChadUseTheMediaWhite) {
  const RgbSpace p3 = space("display-p3");
  const cmsCIEXYZ d65 = cms(xy_to_XYZ(p3.white));
  for (const bool adapted : {true, false}) {
    SCOPED_TRACE(adapted ? "adapted colorants" : "unadapted colorants");
    cmsHPROFILE h = open(*icc_profile_from_space(p3));
    ASSERT_NE(h, nullptr);
    cmsSetProfileVersion(h, 2.1);
    ASSERT_TRUE(cmsWriteTag(h, cmsSigChromaticAdaptationTag, nullptr));  // deletes it
    ASSERT_TRUE(cmsWriteTag(h, cmsSigMediaWhitePointTag, &d65));
    if (!adapted) {
      const Matrix3 m = normalised_primary_matrix(p3);
      const cmsTagSignature tags[3] = {cmsSigRedColorantTag, cmsSigGreenColorantTag,
                                       cmsSigBlueColorantTag};
      for (int i = 0; i < 3; ++i) {
        const cmsCIEXYZ c{m[0][i], m[1][i], m[2][i]};
        ASSERT_TRUE(cmsWriteTag(h, tags[i], &c));
      }
    }
    Result<IccReading> r = space_from_icc(save(h));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->space.name, "display-p3");
    expect_near(r->red, p3.red, test::kIccChromaticity);
    expect_near(r->white, p3.white, test::kIccChromaticity);
    EXPECT_TRUE(r->notes.empty()) << r->notes.front();
  }
}

int sample_into(const cmsUInt16Number in[], cmsUInt16Number out[], void* transform) {
  cmsDoTransform(transform, in, out, 1);
  return 1;
}

// A LUT-based profile (a v2 lut16 A2B0 only: Display P3 sampled on a 33³
// grid into Lab) is approximated and said to be: its primaries are grid corners, so
// they come back to the Lab encoding's precision (16 bits, ~1e-4 in xy after
// the 'chad' inversion; 2e-3 allows for the interpolated ramp's pull on the
// white too).
TEST(IccProfile, ALutProfileIsApproximatedAndReported) {
  const RgbSpace p3 = space("display-p3");
  cmsHPROFILE source = open(*icc_profile_from_space(p3));
  cmsHPROFILE lab = cmsCreateLab2Profile(nullptr);
  cmsHTRANSFORM to_lab = cmsCreateTransform(source, TYPE_RGB_16, lab, TYPE_Lab_16,
                                            INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE);
  ASSERT_NE(to_lab, nullptr);
  cmsPipeline* pipeline = cmsPipelineAlloc(nullptr, 3, 3);
  cmsStage* clut = cmsStageAllocCLut16bit(nullptr, 33, 3, 3, nullptr);
  ASSERT_TRUE(cmsStageSampleCLut16bit(clut, sample_into, to_lab, 0));
  ASSERT_TRUE(cmsPipelineInsertStage(pipeline, cmsAT_BEGIN, clut));

  cmsHPROFILE h = cmsCreateProfilePlaceholder(nullptr);
  cmsSetProfileVersion(h, 2.1);
  cmsSetDeviceClass(h, cmsSigDisplayClass);
  cmsSetColorSpace(h, cmsSigRgbData);
  cmsSetPCS(h, cmsSigLabData);
  ASSERT_TRUE(cmsWriteTag(h, cmsSigAToB0Tag, pipeline));
  ASSERT_TRUE(cmsWriteTag(h, cmsSigMediaWhitePointTag, cmsD50_XYZ()));
  const Matrix3 chad =
      chromatic_adaptation_matrix(xy_to_XYZ(p3.white), {cmsD50_XYZ()->X, 1.0, cmsD50_XYZ()->Z});
  double m[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[3 * r + c] = chad[r][c];
  ASSERT_TRUE(cmsWriteTag(h, cmsSigChromaticAdaptationTag, m));
  cmsMLU* description = cmsMLUalloc(nullptr, 1);
  cmsMLUsetASCII(description, "en", "US", "P3 by table");
  ASSERT_TRUE(cmsWriteTag(h, cmsSigProfileDescriptionTag, description));
  cmsMLUfree(description);
  const std::vector<std::byte> bytes = save(h);
  cmsPipelineFree(pipeline);
  cmsDeleteTransform(to_lab);
  cmsCloseProfile(lab);
  cmsCloseProfile(source);

  Result<IccReading> r = space_from_icc(bytes);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->matrix_shaper);
  EXPECT_EQ(r->description, "P3 by table");
  ASSERT_FALSE(r->notes.empty());
  EXPECT_NE(r->notes.front().find("not a matrix-shaper"), std::string::npos) << r->notes.front();
  expect_near(r->red, p3.red, 2e-3);
  expect_near(r->green, p3.green, 2e-3);
  expect_near(r->blue, p3.blue, 2e-3);
  expect_near(r->white, p3.white, 2e-3);
}

TEST(IccProfile, GreyProfilesGiveSrgbPrimariesWithTheirCurve) {
  cmsToneCurve* gamma = cmsBuildGamma(nullptr, 2.2);
  cmsHPROFILE h = cmsCreateGrayProfile(cmsD50_xyY(), gamma);
  cmsFreeToneCurve(gamma);
  Result<IccReading> r = space_from_icc(save(h));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->space.name, "rgb:0.64,0.33,0.3,0.6,0.15,0.06,D65,gamma:2.2");
  EXPECT_EQ(r->space.transfer, TransferFunction::pure_gamma(2.2));
  EXPECT_TRUE(r->grey);
  EXPECT_TRUE(r->matrix_shaper);
}

TEST(IccProfile, OtherDataAndBrokenProfilesAreErrors) {
  Result<IccReading> lab = space_from_icc(save(cmsCreateLab4Profile(nullptr)));
  ASSERT_FALSE(lab);
  EXPECT_NE(lab.error().message.find("is for Lab data; expected an RGB or grey profile"),
            std::string::npos)
      << lab.error().message;

  std::vector<std::byte> garbage(400, std::byte{0x5A});
  Result<IccReading> g = space_from_icc(garbage);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("cannot be parsed"), std::string::npos) << g.error().message;
  EXPECT_FALSE(space_from_icc(std::vector<std::byte>(20)));
}

}  // namespace
}  // namespace colourconv::fb
