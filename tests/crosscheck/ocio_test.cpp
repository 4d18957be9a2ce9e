// Cross-check of the double-precision Conversion (colour/conversion/colour_space.hpp)
// against OpenColorIO's own built-in transforms (linked into this test only).
// Every OCIO transform here is a BuiltinTransform of a raw config
// (Config::CreateRaw), i.e. OCIO's matrices and curves, never ours
// (src/OpenColorIO/transforms/builtins/Displays.cpp of OCIO 2.1: the XYZ →
// RGB matrix is built from OCIO's primaries table; sRGB is a MONCURVE_REV
// with γ 2.4, offset 0.055; REC.1886 and the G2.x curves are BASIC_REV
// gammas, which clamp negatives to 0; ST-2084 is its fixed function in linear
// nits/100, i.e. OCIO 1.0 = 100 cd/m² where our PQ has 1.0 = 10000 cd/m²).
//
// Each processor is run per pixel (applyRGB) and over a packed float image
// (apply(PackedImageDesc)), with OPTIMIZATION_DEFAULT — which includes
// OPTIMIZATION_FAST_LOG_EXP_POW, SSE approximations of pow — and with
// OPTIMIZATION_LOSSLESS, which keeps the float std::pow.
//
// Inputs: for a display transform, 10⁵ seeded random encoded values of the
// target space taken to XYZ by our Conversion and rounded to float (so the
// XYZ lie inside the target's gamut, where OCIO's clamp of negatives does
// not act), each then converted by both sides from exactly that float.
// Metric: OCIO's output decoded by our exact inverse transfer function and
// compared with our linear result, in linear light relative to the largest
// component (a float pipeline's error is relative; in encoded units a pure
// gamma's slope near black amplifies it without bound); the plain encoded
// difference is printed beside it.
#include <OpenColorIO/OpenColorIO.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/models/hlg.hpp"
#include "colourconv/models/transfer.hpp"
#include "crosscheck/samples.hpp"
#include "tolerances.hpp"

namespace OCIO = OCIO_NAMESPACE;

namespace colourconv {
namespace {

using test::Triple;
using test::Worst;

OCIO::ConstProcessorRcPtr builtin(const std::string& style) {
  OCIO::BuiltinTransformRcPtr t = OCIO::BuiltinTransform::Create();
  t->setStyle(style.c_str());
  return OCIO::Config::CreateRaw()->getProcessor(t);
}

struct ProcessorMode {
  const char* name;
  OCIO::OptimizationFlags flags;
  bool packed;  // apply(PackedImageDesc) rather than applyRGB per pixel
};
constexpr ProcessorMode kModes[] = {
    {"default, applyRGB", OCIO::OPTIMIZATION_DEFAULT, false},
    {"default, packed image", OCIO::OPTIMIZATION_DEFAULT, true},
    {"lossless, applyRGB", OCIO::OPTIMIZATION_LOSSLESS, false},
    {"lossless, packed image", OCIO::OPTIMIZATION_LOSSLESS, true},
};

std::vector<float> run(const OCIO::ConstProcessorRcPtr& p, const ProcessorMode& r,
                       const std::vector<Triple>& in) {
  const OCIO::ConstCPUProcessorRcPtr cpu =
      p->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32, r.flags);
  std::vector<float> px;
  px.reserve(3 * in.size());
  for (const Triple& c : in) px.insert(px.end(), {float(c[0]), float(c[1]), float(c[2])});
  if (r.packed) {
    OCIO::PackedImageDesc image(px.data(), static_cast<long>(in.size()), 1, 3);
    cpu->apply(image);
  } else {
    for (std::size_t i = 0; i < in.size(); ++i) cpu->applyRGB(&px[3 * i]);
  }
  return px;
}

// An OCIO display transform from CIE XYZ (D65) against our xyz → `to`.
// `ocio_scale`: OCIO's XYZ per unit of ours (100 for the PQ displays).
struct Display {
  std::string style;
  RgbSpace to;
  double ocio_scale = 1;
  double tolerance;  // linear light, relative to the largest component
};

void check_display(const Display& d) {
  const ColourSpace target{SpaceKind::RGB, d.to.name, d.to};
  RgbSpace linear_space = d.to;
  linear_space.transfer = TransferFunction{};
  const ColourSpace linear{SpaceKind::RGB, d.to.name + "-linear", linear_space};
  const ColourSpace xyz = test::space("xyz");
  const Conversion to_xyz = Conversion::make(target, xyz).value();
  const Conversion encoded = Conversion::make(xyz, target).value();
  const Conversion to_linear = Conversion::make(xyz, linear).value();

  // Inputs: XYZ in our units, exactly representable once scaled for OCIO.
  std::vector<Triple> ours_in, ocio_in;
  for (const Triple& rgb : test::seeded_float_colours(100000, 2031)) {
    const Triple x = test::apply(to_xyz, rgb);
    const Triple o{double(float(x[0] * d.ocio_scale)), double(float(x[1] * d.ocio_scale)),
                   double(float(x[2] * d.ocio_scale))};
    ocio_in.push_back(o);
    ours_in.push_back({o[0] / d.ocio_scale, o[1] / d.ocio_scale, o[2] / d.ocio_scale});
  }
  const OCIO::ConstProcessorRcPtr p = builtin(d.style);
  for (const ProcessorMode& r : kModes) {
    const std::vector<float> out = run(p, r, ocio_in);
    Worst in_linear, in_encoded;
    for (std::size_t i = 0; i < ours_in.size(); ++i) {
      const Triple e = test::apply(encoded, ours_in[i]), L = test::apply(to_linear, ours_in[i]);
      const double scale = std::max({std::abs(L[0]), std::abs(L[1]), std::abs(L[2]), 1e-300});
      double lin = 0, enc = 0;
      for (int k = 0; k < 3; ++k) {
        lin = std::max(lin, std::abs(d.to.transfer.decode(out[3 * i + k]) - L[k]) / scale);
        enc = std::max(enc, std::abs(out[3 * i + k] - e[k]));
      }
      in_linear.update(lin, ours_in[i]);
      in_encoded.update(enc, ours_in[i]);
    }
    const std::string what = "OCIO \"" + d.style + "\" " + r.name;
    in_linear.print(what + ", linear rel.", "");
    in_encoded.print(what + ", encoded", "");
    EXPECT_LE(in_linear.error, d.tolerance) << what;
  }
}

RgbSpace with_transfer(const std::string& name, TransferFunction tf, const std::string& label) {
  RgbSpace s = rgb_space_by_name(name).value();
  s.transfer = tf;
  s.name = label;
  return s;
}

TEST(OCIO, Version) {
  std::printf("[crosscheck] OpenColorIO %s\n", OCIO::GetVersion());
  SUCCEED();
}

// sRGB: OCIO's moncurve meets its linear segment where value and slope are
// continuous (0.055/1.4 = 0.0392857 encoded, slope 12.9232) instead of IEC
// 61966-2-1's 0.04045 and 12.92, so the two differ below the IEC break.
TEST(OCIO, XYZToSRGB) {
  check_display({"DISPLAY - CIE-XYZ-D65_to_sRGB", rgb_space_by_name("srgb").value(), 1,
                 test::kOCIOMoncurveSRGBSlope + test::kOCIOFloat32Linear});
}

// The same in encoded sRGB, where the curve is well conditioned (its slope
// is at most 12.92), split at the IEC break: above it the two curves are one
// formula; below it they differ by up to kOCIOMoncurveSRGBEncoded.
TEST(OCIO, XYZToSRGBEncoded) {
  const Conversion to_xyz = Conversion::make(test::space("srgb"), test::space("xyz")).value();
  const Conversion encoded = Conversion::make(test::space("xyz"), test::space("srgb")).value();
  const Conversion linear =
      Conversion::make(test::space("xyz"), test::space("srgb-linear")).value();
  std::vector<Triple> in;
  for (const Triple& rgb : test::seeded_float_colours(100000, 2032)) {
    const Triple x = test::apply(to_xyz, rgb);
    in.push_back({double(float(x[0])), double(float(x[1])), double(float(x[2]))});
  }
  // Greys through the region of the two break points, encoded 0–0.06.
  const XYZ D65 = xy_to_XYZ({0.3127, 0.3290});
  for (int i = 0; i <= 20000; ++i) {
    const double Y = sRGB_decode(0.06 * i / 20000);
    in.push_back({double(float(Y * D65.X)), double(float(Y)), double(float(Y * D65.Z))});
  }
  const OCIO::ConstProcessorRcPtr p = builtin("DISPLAY - CIE-XYZ-D65_to_sRGB");
  for (const ProcessorMode& r : kModes) {
    const std::vector<float> out = run(p, r, in);
    Worst above, below;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Triple e = test::apply(encoded, in[i]), L = test::apply(linear, in[i]);
      for (int k = 0; k < 3; ++k) {
        const double d = std::abs(out[3 * i + k] - e[k]);
        (L[k] > 0.0031308 ? above : below).update(d, in[i]);
      }
    }
    const std::string what = std::string("OCIO sRGB encoded ") + r.name;
    above.print(what + ", linear > 0.0031308", "");
    below.print(what + ", linear <= 0.0031308", "");
    EXPECT_LE(above.error, test::kOCIOSRGBEncodedFloat32) << what;
    EXPECT_LE(below.error, test::kOCIOMoncurveSRGBEncoded + test::kOCIOSRGBEncodedFloat32) << what;
  }
}

TEST(OCIO, XYZToRec709BT1886) {
  check_display({"DISPLAY - CIE-XYZ-D65_to_REC.1886-REC.709", rgb_space_by_name("rec709").value(),
                 1, test::kOCIOFloat32Linear});
}

TEST(OCIO, XYZToRec2020BT1886) {
  check_display({"DISPLAY - CIE-XYZ-D65_to_REC.1886-REC.2020", rgb_space_by_name("rec2020").value(),
                 1, test::kOCIOFloat32Linear});
}

TEST(OCIO, XYZToGamma22Rec709) {
  check_display({"DISPLAY - CIE-XYZ-D65_to_G2.2-REC.709",
                 with_transfer("rec709", TransferFunction::pure_gamma(2.2), "rec709-g2.2"), 1,
                 test::kOCIOFloat32Linear});
}

TEST(OCIO, XYZToGamma26P3D65) {
  check_display({"DISPLAY - CIE-XYZ-D65_to_G2.6-P3-D65",
                 with_transfer("display-p3", TransferFunction::pure_gamma(2.6), "p3-d65-g2.6"), 1,
                 test::kOCIOFloat32Linear});
}

// PQ displays: OCIO's XYZ 1.0 is 100 cd/m², ours 10000 cd/m².
TEST(OCIO, XYZToRec2100PQ) {
  check_display({"DISPLAY - CIE-XYZ-D65_to_REC.2100-PQ",
                 with_transfer("rec2020", TransferFunction(TransferKind::PQ), "rec2100-pq"), 100,
                 test::kOCIOPQLinear});
}

TEST(OCIO, XYZToST2084P3D65) {
  check_display({"DISPLAY - CIE-XYZ-D65_to_ST2084-P3-D65",
                 with_transfer("display-p3", TransferFunction(TransferKind::PQ), "p3-d65-pq"), 100,
                 test::kOCIOPQLinear});
}

// The PQ EOTF itself, on every third 16-bit code value and 10⁵ seeded floats.
// OCIO 2.1 builds this built-in as a 4096-entry LUT1D of
// float(100 · EOTF(i/4095)) interpolated linearly (Displays.cpp
// ST_2084::GeneratePQToLinearOps, CreateLut(ops, 4096, …)), so the asserted
// comparison is with the same table made from our PQ_decode; the difference
// from our exact EOTF — the table's interpolation error, largest near black
// where the EOTF bends most — is printed beside it.
double our_pq_lut(double N) {
  constexpr int n = 4096;
  const double p = std::clamp(N, 0.0, 1.0) * (n - 1);
  const int i = std::min(static_cast<int>(p), n - 2);
  const double a = float(100 * PQ_decode(double(i) / (n - 1)));
  const double b = float(100 * PQ_decode(double(i + 1) / (n - 1)));
  return (a + (p - i) * (b - a)) / 100;
}

TEST(OCIO, ST2084ToLinear) {
  std::vector<Triple> in;
  for (int c = 0; c + 2 < 65536; c += 3)
    in.push_back({c / 65535.0, (c + 1) / 65535.0, (c + 2) / 65535.0});
  for (const Triple& t : test::seeded_float_colours(100000, 2033)) in.push_back(t);
  for (Triple& t : in)
    for (double& v : t) v = double(float(v));
  // OCIO's float table index carries an absolute error of about 2⁻²⁵ of a
  // cell, which in the first cell (0 to the first node) is not relative to
  // the value: relative errors are taken against at least the first node,
  // EOTF(1/4095) = 3.7e-6 cd/m².
  const double first_node = our_pq_lut(1.0 / 4095);
  const OCIO::ConstProcessorRcPtr p = builtin("CURVE - ST-2084_to_LINEAR");
  for (const ProcessorMode& r : kModes) {
    const std::vector<float> out = run(p, r, in);
    Worst against_lut, against_exact, against_exact_above;
    for (std::size_t i = 0; i < in.size(); ++i) {
      double lut = 0, exact = 0, exact_above = 0;
      for (int k = 0; k < 3; ++k) {
        const double theirs = out[3 * i + k] / 100.0, ours = PQ_decode(in[i][k]);
        const double model = our_pq_lut(in[i][k]);
        lut = std::max(lut, std::abs(theirs - model) / std::max(model, first_node));
        exact = std::max(exact, std::abs(theirs - ours) / std::max(ours, 1e-300));
        if (in[i][k] >= 0.1) exact_above = std::max(exact_above, std::abs(theirs - ours) / ours);
      }
      against_lut.update(lut, in[i]);
      against_exact.update(exact, in[i]);
      against_exact_above.update(exact_above, in[i]);
    }
    const std::string what = std::string("OCIO \"CURVE - ST-2084_to_LINEAR\" ") + r.name;
    against_lut.print(what + ", vs our 4096 LUT, rel.", "");
    against_exact.print(what + ", vs our exact EOTF, rel.", "");
    against_exact_above.print(what + ", vs exact, N >= 0.1, rel.", "");
    EXPECT_LE(against_lut.error, test::kOCIOLut1DFloat32) << what;
  }
}

// And its inverse: linear nits/100 in 0–100 (0–10000 cd/m²), log-spaced and
// seeded, against our PQ_encode, in code value.
TEST(OCIO, LinearToST2084) {
  std::vector<Triple> in;
  for (int i = 0; i < 30000; ++i) {
    const double v = 100 * std::pow(10.0, -7.0 * i / 29999);  // 1e-5 to 10000 cd/m²
    in.push_back({double(float(v)), double(float(v * 0.5)), double(float(v * 0.25))});
  }
  for (const Triple& t : test::seeded_float_colours(100000, 2034, 0, 100)) in.push_back(t);
  const OCIO::ConstProcessorRcPtr p = builtin("CURVE - LINEAR_to_ST-2084");
  for (const ProcessorMode& r : kModes) {
    const std::vector<float> out = run(p, r, in);
    Worst worst;
    for (std::size_t i = 0; i < in.size(); ++i) {
      double e = 0;
      for (int k = 0; k < 3; ++k)
        e = std::max(e, std::abs(out[3 * i + k] - PQ_encode(in[i][k] / 100)));
      worst.update(e, in[i]);
    }
    const std::string what = std::string("OCIO \"CURVE - LINEAR_to_ST-2084\" ") + r.name;
    worst.print(what + ", code value", "");
    EXPECT_LE(worst.error, test::kOCIOPQEncoded) << what;
  }
}

// Rec.2100 HLG on a 1000 cd/m² display, against our rec2100-hlg (the HLG
// EOTF of models/hlg.hpp, display light relative to the peak). OCIO 2.1's
// built-in (Displays.cpp, CIE_XYZ_D65_to_REC2100_HLG_1000nit) takes XYZ in
// nits/100 to BT.2020, scales by 100 and by 3^γ / L_W, applies the inverse
// OOTF as its REC2100_SURROUND fixed function with exponent 1/γ − 1 of the
// luminance, and then the HLG OETF for scene light 0–3, as a half-domain
// LUT clamped to 0–1. Our XYZ 1.0 is the peak, 1000 cd/m² = OCIO's 10.
// OCIO's surround clamps its luminance below at 1e-4 (of 3^γ at the peak):
// for colours whose relative display luminance is under 1e-4 / 3^γ = 2.7e-5
// it applies another gain, by design; they are left out of the bound and
// their largest difference is printed.
// Inputs: 10⁵ seeded signals (and the cube's corners) taken to XYZ by our
// Conversion, so in gamut (OCIO clamps negatives and signals above 1).
// Metric: OCIO's signal decoded by our EOTF against our display light, in
// linear light relative to the largest component (as the displays above);
// the plain signal difference is printed beside it: it is large (2.4e-4)
// only for components near 0, where √(3E) has an unbounded slope and a float
// rounding of 1e-8 in a near-zero component's light is 1e-4 of signal.
TEST(OCIO, XYZToRec2100HLG1000nit) {
  const ColourSpace hlg = test::space("rec2100-hlg");
  const Conversion to_xyz = Conversion::make(hlg, test::space("xyz")).value();
  const Conversion encoded = Conversion::make(test::space("xyz"), hlg).value();
  const Conversion to_linear =
      Conversion::make(test::space("xyz"), test::space("rec2020-linear")).value();
  constexpr double kOCIOScale = 10;  // OCIO's XYZ per unit of ours
  const double gamma = HLG_gamma(hlg.hlg);
  const double min_luminance = 1e-4 / std::pow(3.0, gamma);  // relative display luminance
  std::vector<Triple> ours_in, ocio_in;
  for (const Triple& signal : test::seeded_float_colours(100000, 2035)) {
    const Triple x = test::apply(to_xyz, signal);
    const Triple o{double(float(x[0] * kOCIOScale)), double(float(x[1] * kOCIOScale)),
                   double(float(x[2] * kOCIOScale))};
    ocio_in.push_back(o);
    ours_in.push_back({o[0] / kOCIOScale, o[1] / kOCIOScale, o[2] / kOCIOScale});
  }
  const OCIO::ConstProcessorRcPtr p = builtin("DISPLAY - CIE-XYZ-D65_to_REC.2100-HLG-1000nit");
  for (const ProcessorMode& r : kModes) {
    const std::vector<float> out = run(p, r, ocio_in);
    Worst in_linear, in_signal, below_minimum;
    for (std::size_t i = 0; i < ours_in.size(); ++i) {
      const Triple e = test::apply(encoded, ours_in[i]), L = test::apply(to_linear, ours_in[i]);
      const RGB theirs = HLG_EOTF({out[3 * i], out[3 * i + 1], out[3 * i + 2]}, hlg.hlg);
      const double F[3] = {theirs.R / hlg.hlg.L_W, theirs.G / hlg.hlg.L_W, theirs.B / hlg.hlg.L_W};
      const double scale = std::max({std::abs(L[0]), std::abs(L[1]), std::abs(L[2]), 1e-300});
      double lin = 0, sig = 0;
      for (int k = 0; k < 3; ++k) {
        lin = std::max(lin, std::abs(F[k] - L[k]) / scale);
        sig = std::max(sig, std::abs(out[3 * i + k] - e[k]));
      }
      if (ours_in[i][1] < min_luminance) {
        below_minimum.update(lin, ours_in[i]);
        continue;
      }
      in_linear.update(lin, ours_in[i]);
      in_signal.update(sig, ours_in[i]);
    }
    const std::string what = std::string("OCIO Rec.2100-HLG-1000nit ") + r.name;
    in_linear.print(what + ", linear rel.", "");
    in_signal.print(what + ", signal", "");
    below_minimum.print(what + ", Y < 2.7e-5, linear rel.", "");
    EXPECT_LE(in_linear.error, test::kOCIOHLGLinear) << what;
  }
}

}  // namespace
}  // namespace colourconv
