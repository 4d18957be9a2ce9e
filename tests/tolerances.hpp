// Every tolerance the tests use, named, with the reason for its size.
#pragma once

namespace colourconv::test {

// Double-precision arithmetic over a few hundred terms (a 471-point sum, a
// 3×3 inverse): a few units in the 15th digit.
inline constexpr double kDoubleRounding = 1e-12;

// The CIE 15 tables print chromaticities to 5 decimals: a value reproduces
// the table when it rounds to it, i.e. lies within half a unit of the 5th.
inline constexpr double kTable5Decimals = 0.5e-5;
// data/README.md quotes 1 nm results to 6 decimals.
inline constexpr double kQuoted6Decimals = 0.5e-6;

// CCT accurate to 0.1 K, Duv to 1e-5 over 1000–40000 K, |Duv| ≤ 0.05.
inline constexpr double kCCT_K = 0.1;
inline constexpr double kDuv = 1e-5;
// The suite pins the CCT of A and D65 to their quoted values within 0.5 K (the
// quotes have one decimal and depend on the summation range).
inline constexpr double kQuotedCCT_K = 0.5;

// A 10 nm sampling interpolated by the default method lands within
// 5e-4 of the 1 nm result (XYZ with Y of the white = 1).
inline constexpr double kInterpolated10nmXYZ = 5e-4;

// data/README.md self-check (a) quotes Σȳ to 7 decimals (106.8569171).
inline constexpr double kQuoted7Decimals = 0.5e-7;
// CIE metadata column sums have 12+ decimals; a 471-term double sum is good to ~1e-13.
inline constexpr double kCIEMetadataSum = 1e-9;
// data/README.md quotes the D65 column sum to 3 decimals (40852.204).
inline constexpr double kQuoted3Decimals = 0.5e-3;
// data/README.md XYZ on the Y = 100 scale to 4 decimals: half a unit, on the Y = 1 scale.
inline constexpr double kQuotedXYZ100_4Decimals = 0.5e-6;
// CIE 15 Table T.3 XYZ on the Y = 100 scale to 2 decimals: half a unit, on the Y = 1 scale.
inline constexpr double kQuotedXYZ100_2Decimals = 0.5e-4;
// CIE 15:2004 Table T.8.1 prints the F-series chromaticities to 4 decimals.
inline constexpr double kTable4Decimals = 0.5e-4;
// The CIE A table is Planck's law to 6 significant figures (data/README.md: max 4.8e-6).
inline constexpr double kSixSignificantFigures = 5e-6;
// Daylight tables print 3 decimals; +1e-9 as a printed tie (D50 555 nm 101.1585) is inexact.
inline constexpr double kDaylightTable3Decimals = 0.5e-3 + 1e-9;
// The bound for CIE 15's daylight method against the CIE 1 nm D65 file.
inline constexpr double kDaylightD65File = 1e-3;

// colour-science docstrings print 7 decimals then "..." (truncated): within 1e-7.
inline constexpr double kTruncated7Decimals = 1e-7;
// colour-science reports the nearest 1 nm locus sample; we interpolate: half a sample.
inline constexpr double kNearestSample_nm = 0.5;
// A ray through a 1 nm locus vertex, intersected in double from coordinates of order 0.1–1.
inline constexpr double kLocusVertexWavelength_nm = 1e-6;
// The same intersection, as purity |colour − white| / |B − white|.
inline constexpr double kSpectralPointPurity = 1e-9;
// dominant_wavelength.hpp: the folded 1931 red end is "constant to six decimals".
inline constexpr double kFoldedLocusChromaticity = 1e-6;
// A 1e-6 shift of B along a white-to-red ray of length ~0.4 changes purity by ~2.5e-6.
inline constexpr double kFoldedLocusPurity = 1e-5;

// Ohno 2013 unrefined, our 1 % table vs colour-science's 0.1 % and 360–780 nm: a few K.
inline constexpr double kOhnoTableCCT_K = 3;

// Central difference at h = 1e-5 T: O(h²) truncation, well under 1e-6 of the slope.
inline constexpr double kCentralDifference = 1e-6;
// One-sided difference of L*(t) at h = 1e-7 beside (6/29)³: off by h/(3t) ≈ 4e-6 relative.
inline constexpr double kOneSidedDifference = 1e-5;

// Sprague from 10 nm to 1 nm within 1e-4 of a smooth test function.
inline constexpr double kSprague10nmSmooth = 1e-4;

// IEC 61966-2-1 publishes the sRGB matrix rounded to 4 decimals.
inline constexpr double kIECMatrix4Decimals = 5e-5;
// IEC's rounded constants make sRGB's branches miss by 2.9e-8 (encode) and 2.3e-9 (decode).
inline constexpr double kSRGBBranchMismatch = 5e-8;

// Round trips between invertible spaces over a dense grid, in double.
inline constexpr double kRoundTripDouble = 1e-9;
// Sharma, Wu & Dalal 2005 Table 1 prints ΔE00 to 4 decimals: half a unit of the 4th.
inline constexpr double kSharmaTable4Decimals = 0.5e-4;
// colour-science test_delta_e.py quotes ΔE00 to 8 decimals (rounded or cut): one unit.
inline constexpr double kQuoted8Decimals = 1e-8;
// A quoted ΔE00 made with mean hue h̄' + 360° (not Sharma's): Δθ off by 2.2e-4°, ΔE00 by 1.6e-4.
inline constexpr double kCIEDE2000MeanHue360 = 2e-4;
// Ottosson's table of XYZ and OKLab pairs is rounded to 3 decimals: half a unit.
inline constexpr double kOttossonTable3Decimals = 0.5e-3;
// Ottosson's M2 has 10 decimals; its rows sum to (1, 0, 0) only within 4e-8 (sRGB white → OKLab).
inline constexpr double kOKLabMatrixDecimals = 1e-7;
// His printed M2⁻¹ is not the inverse of the printed M2 (up to 5.5e-8); cubed, ×4: 2.5e-7 in RGB.
inline constexpr double kOttossonPrintedInverse = 1e-6;
// His XYZ M1 sends D65 (0.3127, 0.3290) to b = −1.2e-4; his sRGB matrix sends white to 0.
inline constexpr double kOKLabXYZvsSRGBMatrix = 2e-4;

// The float pixel pipeline against the double path (transform.hpp): a
// decode, a 3×3 product and an encode in float, each good to about 1e-7
// relative, with the sRGB encode's slope up to 12.92 near black.
inline constexpr double kFloatPipeline = 2e-6;

// Cross-checks against Little CMS 2 (tests/crosscheck/lcms2_test.cpp).
// lcms2 stores each pipeline stage's output as a float (2⁻²⁴ relative) with
// double arithmetic inside a stage: a handful of float roundings of values
// ≤ 2 along curves → matrix → matrix → curves, in linear light (XYZ, linear RGB).
inline constexpr double kLcms2Float32Linear = 1e-6;
// Its 8-bit matrix-shaper optimisation works in 1.14 fixed point (q = 2⁻¹⁴):
// input curve table rounded (½q per channel), matrix coefficients rounded
// (½q each, times inputs ≤ 1), the product rounded to q (½q) and the output
// curve indexed at that q: ≤ ½q·‖row‖₁ + 1½q + ½q < 3q for rows with ‖row‖₁ < 2.
inline constexpr double kLcms2Fixed14Linear = 3.0 / 16384;
// Its 16 → 8-bit step rounds an already rounded 16-bit value: ½ code + ½/257.
inline constexpr double kLcms2Rounding16To8Codes = 0.5 + 0.5 / 257;
// A 16-bit output is rounded once (_cmsQuickSaturateWord): ½ code, and a float
// result within a float rounding of a tie: + 1e-3 code.
inline constexpr double kLcms2Rounding16Codes = 0.5 + 1e-3;
// Lab from the float pipeline: lcms2 stores Lab normalised as floats (L/100,
// (a + 128)/255, (b + 128)/255: up to 255·2⁻²⁵ ≈ 7.6e-6 per channel) and takes
// it from float XYZ (2⁻²⁴ relative, a* changing by 500/3·f(X) ≈ 170 per unit
// of relative X: ≈ 1e-5): a few 1e-5 in ΔE*ab.
inline constexpr double kLcms2Float32Lab = 1e-4;
// lcms2's default 16-bit transform against the same 33³ CLUT built from our
// double results: nodes rounded to 16 bits on both sides (a node may round
// the other way: 1 code), its 16.16 fixed-point interpolation (1 code).
inline constexpr double kLcms2Clut16Codes = 2;

// Gamut mapping toward the white: the mapped xy is on the line from the white through the
// colour's xy; xy recomputed from mapped linear RGB (a 3×3 product and a division) strays from
// the line by rounding, a few units in the 16th digit of coordinates below 1.
inline constexpr double kGamutWhiteLine = 1e-12;
// CSS Color 4 gamut mapping (constants_issue3.md §6) returns a clipped colour within JND = 0.02
// (ΔEOK) of a colour with the origin's L and h, except that the last bisection step may end at
// chroma `max`, one epsilon (1e-4) step of chroma beyond the last E < JND; clipping can stretch
// that step (OKLab's cube root is steep near 0): allowed ×10. Measured: ≤ 0.01997.
inline constexpr double kCSSGamutMapResult = 0.02 + 1e-3;
// The same for imaginary colours near a cone response of 0 (ProPhoto's primaries allow them),
// where the published step 19 may return a clip with E ≥ JND: 0.0284 measured over 1.2e5
// random ProPhoto colours, 0.0261 for the case the test shows.
inline constexpr double kCSSGamutMapImaginary = 0.03;

// Cross-checks against OpenColorIO 2.1 built-ins (tests/crosscheck/ocio_test.cpp).
// Float CPU processors: the XYZ → RGB matrix in float (coefficients up to 3.2
// on inputs up to 1: a few 2⁻²⁴ roundings of terms up to 3) and the curve in
// float, in linear light relative to the colour's largest component. The same
// bound is used with OPTIMIZATION_DEFAULT, whose FAST_LOG_EXP_POW may replace
// pow by SSE approximations: with Debian's 2.1.2 both modes give identical output.
inline constexpr double kOCIOFloat32Linear = 1e-6;
// The same error in encoded sRGB: a linear error ≤ kOCIOFloat32Linear times
// the curve's largest slope, 12.92.
inline constexpr double kOCIOSRGBEncodedFloat32 = 12.92 * kOCIOFloat32Linear;
// OCIO's sRGB is a MONCURVE_REV with γ 2.4 and offset 0.055, whose linear
// segment starts where value and slope are continuous: encoded 0.055/1.4 =
// 0.0392857, linear 0.0030399, slope ((γ−1)/o)^(γ−1)·((1+o)/γ)^γ = 12.92321,
// instead of IEC 61966-2-1's 0.04045, 0.0031308 and 12.92. Below the break
// the two are linear with slopes 2.48e-4 apart (relative); the encoded
// difference peaks at the moncurve break, (12.92321 − 12.92)·0.0030399 =
// 9.8e-6 (notes/constants_issue3.md §9 measured 9.76e-6 on greys).
inline constexpr double kOCIOMoncurveSRGBSlope = 2.5e-4;
inline constexpr double kOCIOMoncurveSRGBEncoded = 1e-5;
// A LUT1D of float nodes interpolated in float, against the same table made
// from our values: the nodes agree to a float rounding, the interpolation
// adds a few more (2⁻²⁴ each), relative.
inline constexpr double kOCIOLut1DFloat32 = 1e-6;
// The PQ displays: a code error e (≤ 7e-8 for OCIO's linear → ST 2084, see
// kOCIOPQEncoded) is a relative luminance error e·dlnY/dN, and dlnY/dN of the
// EOTF grows toward black: 9.6 at N = 1, 26 at 0.1, 99 at 0.02. Relative to
// the largest component, whose code is above 0.02 for all but a few in 10⁵
// of the seeded colours (the black corner is exact): ≤ 7e-8 · 99 < 1e-5.
inline constexpr double kOCIOPQLinear = 1e-5;
// OCIO's linear → ST 2084: a half-float-domain LUT (nodes at every half value,
// 2⁻¹⁰ apart relative) of float code values, linearly interpolated: its
// curvature error on x^m1-like segments is ~m1(1−m1)/8·2⁻²⁰ ≈ 2e-8, plus the
// float node rounding (≤ 6e-8 for codes ≤ 1).
inline constexpr double kOCIOPQEncoded = 2e-7;

// Our Transform (transform.hpp) against lcms2 (tests/crosscheck/lcms2_test.cpp): our side's
// budgets as transform.hpp documents them; lcms2's side is the kLcms2* above, and each check
// allows the sum of the two.
// Integer outputs are rounded to the nearest code (transform.hpp): ½ code.
inline constexpr double kTransformRoundingCodes = 0.5;
// uint8 output: the nearest code to the encoding of a linear value that the 16-bit index of the
// encoding table has moved by ≤ 1/65535 (transform.hpp; rounding the index moves it by ½/65535,
// the float decode and 3×3 product add a few 2⁻²⁴, well inside the other half).
inline constexpr double kTransform8Linear = 1.0 / 65535;
// uint16 output: within 1 code of round(65535·v) (transform.hpp), so the code stands for
// 65535·v ± (1 + kTransformRoundingCodes), with no linear error beside it.
inline constexpr double kTransform16Codes = 1;
// float output: within kFloatPipeline (2e-6) of the double path in encoded units
// (transform.hpp), in linear light times the steepest decode over 0–1 of the targets checked:
// γ 2.4 at 1 (BT.1886, our rec2020; Adobe RGB's 563/256 is less).
inline constexpr double kTransformFloatLinear = 2.4 * kFloatPipeline;
// float XYZ: kFloatPipeline, absolute (XYZ is linear; transform.hpp).
inline constexpr double kTransformFloatXYZ = kFloatPipeline;
// float Lab: kFloatPipeline of its 0–100 scale per component (transform.hpp), 2e-4 each, so
// ΔE*ab ≤ √3 · 2e-4 (√3 rounded up).
inline constexpr double kTransformFloatLabDeltaE = 1.7321 * 100 * kFloatPipeline;

}  // namespace colourconv::test

namespace colourconv::test {

// colour-science's test_itur_bt_2100.py quotes its double results in full
// (15–17 significant digits); the same BT.2100 HLG formulas evaluated in
// another order differ by a few ulps of each pow and log: 1e-12 relative.
inline constexpr double kQuotedDoubleRelative = 1e-12;

}  // namespace colourconv::test

namespace colourconv::test {

// OpenColorIO 2.1's Rec.2100-HLG-1000nit display against our rec2100-hlg
// (tests/crosscheck/ocio_test.cpp), in linear display light relative to the
// largest component. Its float path has the XYZ → RGB matrix and scales of
// the other displays (kOCIOFloat32Linear) and, in place of one curve, two
// stages: the surround's float luminance and powf gain, which rescales all
// three components, and the OETF as a LUT of float nodes interpolated between
// half-float inputs (2⁻¹⁰ apart, relative), whose signal error is relative
// too (≤ about 1e-7) and grows by 2γ = 2.4 when decoded: twice the one-stage
// budget. Measured with OCIO 2.1.2: 6.0e-7 in every optimisation mode.
inline constexpr double kOCIOHLGLinear = 2 * kOCIOFloat32Linear;

}  // namespace colourconv::test

namespace colourconv::test {

// The CMY/CMYK formulas of the compiled path in float (transform.hpp) against
// models/cmyk.hpp in double on the same encoded RGB: a float sample (rounded
// to 2⁻²⁴ relative), then w − R, 1/w and one product, or the ramp's product
// and sum, each 2⁻²⁴ relative on values ≤ 1. Written as 1 − R/w the result
// depends on ratios, so float's relative precision carries through dark
// colours where 1 − K is small: a few 6e-8.
inline constexpr double kFloatCMYK = 5e-7;
// RGB → CMYK → RGB in 8 bits (all 256³ colours): each ink is rounded to the
// nearest code (½ code), and decoding scales C' by 1 − K ≤ 1 and adds the
// rounding of K: the decoded code lands within 1 of the original.
inline constexpr long kCMYKRoundTrip8Codes = 1;

}  // namespace colourconv::test
