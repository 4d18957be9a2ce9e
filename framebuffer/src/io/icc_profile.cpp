#include "colourconv/fb/io/icc_profile.hpp"

#include <lcms2.h>

#include <cmath>
#include <memory>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/algebra/matrix3.hpp"
#include "colourconv/printable.hpp"
#include "io/space_match.hpp"

namespace colourconv::fb {

namespace {

using io_detail::SampledCurve;

// An lcms2 context whose first error message is kept for ours.
class LcmsContext {
 public:
  LcmsContext() : context_(cmsCreateContext(nullptr, this)) {
    cmsSetLogErrorHandlerTHR(context_, &LcmsContext::log);
  }
  ~LcmsContext() { cmsDeleteContext(context_); }
  LcmsContext(const LcmsContext&) = delete;
  LcmsContext& operator=(const LcmsContext&) = delete;

  cmsContext get() const noexcept { return context_; }
  std::string message() const { return message_.empty() ? "no reason given" : message_; }

 private:
  static void log(cmsContext context, cmsUInt32Number, const char* text) {
    auto* self = static_cast<LcmsContext*>(cmsGetContextUserData(context));
    if (self != nullptr && self->message_.empty() && text != nullptr) self->message_ = text;
  }
  cmsContext context_;
  std::string message_;
};

struct ProfileCloser {
  void operator()(void* h) const noexcept { cmsCloseProfile(h); }
};
using Profile = std::unique_ptr<void, ProfileCloser>;
struct CurveFreer {
  void operator()(cmsToneCurve* c) const noexcept { cmsFreeToneCurve(c); }
};
using Curve = std::unique_ptr<cmsToneCurve, CurveFreer>;
struct TransformDeleter {
  void operator()(void* t) const noexcept { cmsDeleteTransform(t); }
};
using LcmsTransform = std::unique_ptr<void, TransformDeleter>;

XYZ to_XYZ(const cmsCIEXYZ& c) {
  return {c.X, c.Y, c.Z};
}

xy XYZ_to_chromaticity(const XYZ& c) {
  const double sum = c.X + c.Y + c.Z;
  return sum != 0 ? xy{c.X / sum, c.Y / sum} : xy{0, 0};
}

bool near(const XYZ& a, const XYZ& b, double tolerance) {
  return std::abs(a.X - b.X) <= tolerance && std::abs(a.Y - b.Y) <= tolerance &&
         std::abs(a.Z - b.Z) <= tolerance;
}

// The header's colour-space field as a plain number: a profile may hold
// any four bytes there, which are no value of lcms2's enum.
std::string signature_name(std::uint32_t s) {
  switch (s) {
    case cmsSigCmykData:
      return "CMYK";
    case cmsSigCmyData:
      return "CMY";
    case cmsSigLabData:
      return "Lab";
    case cmsSigXYZData:
      return "XYZ";
    case cmsSigYCbCrData:
      return "YCbCr";
    case cmsSigHsvData:
      return "HSV";
    case cmsSigHlsData:
      return "HLS";
    default:
      break;
  }
  char text[5];
  const std::uint32_t v = s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
    text[i] = (c >= 32 && c < 127) ? c : '?';
  }
  text[4] = 0;
  return std::string("'") + text + "'";
}

SampledCurve sample(const cmsToneCurve* curve) {
  SampledCurve c(io_detail::kCurveSamples);
  for (int i = 0; i < io_detail::kCurveSamples; ++i)
    c[static_cast<std::size_t>(i)] = cmsEvalToneCurveFloat(
        curve, static_cast<cmsFloat32Number>(i) / (io_detail::kCurveSamples - 1));
  return c;
}

// The adaptation from what the profile stores (D50-relative) back to the
// native white, and that white (header comment of icc_profile.hpp).
struct Adaptation {
  Matrix3 to_native = Matrix3::identity();
  XYZ white;
};

Adaptation native_adaptation(cmsHPROFILE h, const XYZ& colorant_sum,
                             std::vector<std::string>& notes, const std::string& what) {
  const XYZ d50 = to_XYZ(*cmsD50_XYZ());
  Adaptation a{Matrix3::identity(), d50};
  if (const auto* chad = static_cast<const double*>(cmsReadTag(h, cmsSigChromaticAdaptationTag))) {
    Matrix3 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = chad[3 * r + c];
    a.to_native = inverse(m);
    a.white = to_XYZ(a.to_native * to_vector(d50));
    return a;
  }
  const auto* wtpt = static_cast<const cmsCIEXYZ*>(cmsReadTag(h, cmsSigMediaWhitePointTag));
  if (wtpt == nullptr || wtpt->Y <= 0) return a;
  // The white with Y = 1, as the PCS's D50 is.
  const XYZ white{wtpt->X / wtpt->Y, 1.0, wtpt->Z / wtpt->Y};
  if (near(white, d50, 2e-3)) return a;
  // s15Fixed16 colorants sum to their white within a few units of 1e-5 each.
  constexpr double kSumTolerance = 2e-3;
  if (near(colorant_sum, white, kSumTolerance)) {
    a.white = white;  // unadapted colorants
    return a;
  }
  if (!near(colorant_sum, d50, kSumTolerance))
    notes.push_back(what +
                    ": its colorants sum neither to D50 nor to its media white; taken as "
                    "adapted to D50 from the media white");
  a.to_native = chromatic_adaptation_matrix(d50, white, AdaptationMethod::bradford);
  a.white = white;
  return a;
}

Result<IccReading> read_rgb(cmsHPROFILE h, cmsContext context, IccReading reading,
                            const std::string& what) {
  XYZ stored[3];
  SampledCurve curve;
  reading.matrix_shaper = cmsIsMatrixShaper(h) != 0;
  if (reading.matrix_shaper) {
    const cmsTagSignature colorant_tags[3] = {cmsSigRedColorantTag, cmsSigGreenColorantTag,
                                              cmsSigBlueColorantTag};
    const cmsTagSignature trc_tags[3] = {cmsSigRedTRCTag, cmsSigGreenTRCTag, cmsSigBlueTRCTag};
    SampledCurve curves[3];
    for (int i = 0; i < 3; ++i) {
      const auto* c = static_cast<const cmsCIEXYZ*>(cmsReadTag(h, colorant_tags[i]));
      const auto* t = static_cast<const cmsToneCurve*>(cmsReadTag(h, trc_tags[i]));
      if (c == nullptr || t == nullptr)
        return Error{what + ": its colorant or tone curve tags cannot be read"};
      stored[i] = to_XYZ(*c);
      curves[i] = sample(t);
    }
    const double spread = std::max(io_detail::curve_distance(curves[0], curves[1]),
                                   io_detail::curve_distance(curves[2], curves[1]));
    if (spread > kTransferCurveTolerance)
      reading.notes.push_back(what +
                              ": its red, green and blue tone curves differ; the green one "
                              "is used for all three");
    curve = curves[1];
    if (cmsIsTag(h, cmsSigAToB0Tag))
      reading.notes.push_back(what +
                              ": it also has lookup tables (A2B0), which colour managers "
                              "prefer; its matrix and curves were used");
  } else {
    // LUT-based: what it makes of pure R, G, B, white and a neutral ramp.
    Profile xyz(cmsCreateXYZProfileTHR(context));
    if (!xyz) return Error{what + ": lcms2 cannot make an XYZ profile"};
    LcmsTransform t(cmsCreateTransformTHR(context, h, TYPE_RGB_DBL, xyz.get(), TYPE_XYZ_DBL,
                                          INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE));
    if (!t) return Error{what + ": it is not a matrix-shaper and lcms2 cannot use its tables"};
    const double primaries[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    cmsCIEXYZ out[4];
    cmsDoTransform(t.get(), primaries, out, 4);
    for (int i = 0; i < 3; ++i) stored[i] = to_XYZ(out[i]);
    const double white_Y = out[3].Y > 0 ? out[3].Y : 1;
    curve.resize(io_detail::kCurveSamples);
    for (int i = 0; i < io_detail::kCurveSamples; ++i) {
      const double v = static_cast<double>(i) / (io_detail::kCurveSamples - 1);
      const double grey[3] = {v, v, v};
      cmsCIEXYZ o;
      cmsDoTransform(t.get(), grey, &o, 1);
      curve[static_cast<std::size_t>(i)] = o.Y / white_Y;
    }
    reading.notes.push_back(what +
                            ": it is not a matrix-shaper (it maps colours by lookup "
                            "tables); approximated by the primaries and neutral tone curve "
                            "it gives");
  }
  const XYZ sum{stored[0].X + stored[1].X + stored[2].X, stored[0].Y + stored[1].Y + stored[2].Y,
                stored[0].Z + stored[1].Z + stored[2].Z};
  const Adaptation a = native_adaptation(h, sum, reading.notes, what);
  xy primaries[3];
  for (int i = 0; i < 3; ++i)
    primaries[i] = XYZ_to_chromaticity(to_XYZ(a.to_native * to_vector(stored[i])));
  reading.red = primaries[0], reading.green = primaries[1], reading.blue = primaries[2];
  reading.white = XYZ_to_chromaticity(a.white);
  Result<io_detail::SpaceMatch> match = io_detail::identify_space(
      reading.red, reading.green, reading.blue, reading.white, curve, what);
  if (!match) return match.error();
  reading.space = match->space;
  reading.builtin = match->builtin;
  for (std::string& n : match->notes) reading.notes.push_back(std::move(n));
  return reading;
}

Result<IccReading> read_grey(cmsHPROFILE h, IccReading reading, const std::string& what) {
  const auto* t = static_cast<const cmsToneCurve*>(cmsReadTag(h, cmsSigGrayTRCTag));
  if (t == nullptr) return Error{what + ": a grey profile without a grey tone curve (kTRC)"};
  const RgbSpace& srgb = sRGB_space();
  reading.red = srgb.red, reading.green = srgb.green, reading.blue = srgb.blue;
  reading.white = srgb.white;
  reading.grey = true;
  reading.matrix_shaper = cmsIsMatrixShaper(h) != 0;  // a grey TRC profile
  Result<io_detail::SpaceMatch> match =
      io_detail::identify_space(srgb.red, srgb.green, srgb.blue, srgb.white, sample(t), what);
  if (!match) return match.error();
  reading.space = match->space;
  reading.builtin = match->builtin;
  for (std::string& n : match->notes) reading.notes.push_back(std::move(n));
  return reading;
}

// The transfer function as the curve from encoded values to linear light.
Curve tone_curve(cmsContext context, const TransferFunction& transfer) {
  switch (transfer.kind()) {
    case TransferKind::linear:
      return Curve(cmsBuildGamma(context, 1.0));
    case TransferKind::gamma:
      return Curve(cmsBuildGamma(context, transfer.gamma()));
    case TransferKind::BT1886:  // ITU-R BT.1886 with Lw = 1, Lb = 0: V^2.4
      return Curve(cmsBuildGamma(context, 2.4));
    case TransferKind::adobe_RGB:  // Adobe RGB (1998) §4.3.1.2: 2 51/256
      return Curve(cmsBuildGamma(context, 563.0 / 256.0));
    default:
      break;
  }
  // ICC parametric type 4: Y = (aX + b)^g for X ≥ d, Y = cX below.
  auto parametric = [&](double g, double a, double b, double c, double d) {
    const cmsFloat64Number p[5] = {g, a, b, c, d};
    return Curve(cmsBuildParametricToneCurve(context, 4, p));
  };
  switch (transfer.kind()) {
    case TransferKind::sRGB:  // IEC 61966-2-1:1999 §5.2
      return parametric(2.4, 1 / 1.055, 0.055 / 1.055, 1 / 12.92, 0.04045);
    case TransferKind::ProPhoto:  // ISO 22028-2: 16 L below 1/512, L^(1/1.8) above
      return parametric(1.8, 1, 0, 1.0 / 16, 16.0 / 512);
    case TransferKind::rec709_OETF:  // ITU-R BT.709-6 item 1.2, inverted
      return parametric(1 / 0.45, 1 / 1.099, 0.099 / 1.099, 1 / 4.5, 4.5 * 0.018);
    case TransferKind::rec2020_OETF: {  // ITU-R BT.2020-2 Table 4, inverted
      const double alpha = 1.09929682680944, beta = 0.018053968510807;
      return parametric(1 / 0.45, 1 / alpha, (alpha - 1) / alpha, 1 / 4.5, 4.5 * beta);
    }
    default:
      break;
  }
  constexpr int kEntries = 4096;
  std::vector<cmsFloat32Number> table(kEntries);
  for (int i = 0; i < kEntries; ++i)
    table[static_cast<std::size_t>(i)] =
        static_cast<cmsFloat32Number>(transfer.decode(static_cast<double>(i) / (kEntries - 1)));
  return Curve(cmsBuildTabulatedToneCurveFloat(context, kEntries, table.data()));
}

bool write_text_tag(cmsHPROFILE h, cmsContext context, cmsTagSignature tag,
                    const std::string& text) {
  cmsMLU* mlu = cmsMLUalloc(context, 1);
  if (mlu == nullptr) return false;
  const bool ok = cmsMLUsetASCII(mlu, "en", "US", text.c_str()) && cmsWriteTag(h, tag, mlu);
  cmsMLUfree(mlu);
  return ok;
}

}  // namespace

Result<IccReading> space_from_icc(std::span<const std::byte> bytes) {
  if (bytes.size() < 132)
    return Error{"an ICC profile of " + std::to_string(bytes.size()) +
                 " bytes is too short; expected a 128-byte header and a tag table"};
  LcmsContext context;
  Profile profile(cmsOpenProfileFromMemTHR(context.get(), bytes.data(),
                                           static_cast<cmsUInt32Number>(bytes.size())));
  if (!profile)
    return Error{"the ICC profile cannot be parsed (lcms2: " + context.message() +
                 "); expected an ICC v2 or v4 profile"};
  cmsHPROFILE h = profile.get();
  IccReading reading;
  char description[256] = {};
  cmsGetProfileInfoASCII(h, cmsInfoDescription, "en", "US", description, sizeof description);
  reading.description = description;
  const std::string what = reading.description.empty()
                               ? std::string("the ICC profile (no description)")
                               : "the ICC profile '" + printable(reading.description, 80) + "'";
  const std::uint32_t data = cmsGetColorSpace(h);
  if (data == cmsSigRgbData) return read_rgb(h, context.get(), std::move(reading), what);
  if (data == cmsSigGrayData) return read_grey(h, std::move(reading), what);
  return Error{what + " is for " + signature_name(data) + " data; expected an RGB or grey profile"};
}

Result<std::vector<std::byte>> icc_profile_from_space(const RgbSpace& space, IccData data) {
  LcmsContext context;
  const cmsCIExyY white{space.white.x, space.white.y, 1.0};
  const cmsCIExyYTRIPLE primaries{{space.red.x, space.red.y, 1.0},
                                  {space.green.x, space.green.y, 1.0},
                                  {space.blue.x, space.blue.y, 1.0}};
  const Curve curve = tone_curve(context.get(), space.transfer);
  if (!curve)
    return Error{"cannot make a tone curve for " + space.transfer.name() +
                 " (lcms2: " + context.message() + ")"};
  cmsToneCurve* curves[3] = {curve.get(), curve.get(), curve.get()};
  Profile profile(data == IccData::Grey
                      ? cmsCreateGrayProfileTHR(context.get(), &white, curve.get())
                      : cmsCreateRGBProfileTHR(context.get(), &white, &primaries, curves));
  if (!profile)
    return Error{"cannot make an ICC profile for " + space.name + " (lcms2: " + context.message() +
                 ")"};
  if (!write_text_tag(profile.get(), context.get(), cmsSigProfileDescriptionTag, space.name) ||
      !write_text_tag(profile.get(), context.get(), cmsSigCopyrightTag, "No copyright, use freely"))
    return Error{"cannot write the description of the ICC profile for " + space.name +
                 " (lcms2: " + context.message() + ")"};
  cmsUInt32Number size = 0;
  if (!cmsSaveProfileToMem(profile.get(), nullptr, &size) || size == 0)
    return Error{"cannot serialise the ICC profile for " + space.name +
                 " (lcms2: " + context.message() + ")"};
  std::vector<std::byte> bytes(size);
  if (!cmsSaveProfileToMem(profile.get(), bytes.data(), &size))
    return Error{"cannot serialise the ICC profile for " + space.name +
                 " (lcms2: " + context.message() + ")"};
  bytes.resize(size);
  // The header's creation date (ICC.1:2010 §7.2.1, bytes 24–35: year, month,
  // day, hour, minute, second as big-endian uInt16) is the time of writing in
  // lcms2; a fixed one makes the same image give the same file on every run.
  // 2000-01-01 00:00:00 UTC; the profile ID (bytes 84–99) stays zero, "not
  // computed", so nothing else depends on the date.
  constexpr std::uint16_t kDate[6] = {2000, 1, 1, 0, 0, 0};
  if (bytes.size() >= 36)
    for (std::size_t i = 0; i < 6; ++i) {
      bytes[24 + 2 * i] = static_cast<std::byte>(kDate[i] >> 8);
      bytes[25 + 2 * i] = static_cast<std::byte>(kDate[i] & 0xFF);
    }
  return bytes;
}

}  // namespace colourconv::fb
