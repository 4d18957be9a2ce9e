#include "colourconv/models/transfer.hpp"

#include <cmath>

#include <fmt/format.h>

#include "colourconv/models/lab.hpp"
#include "detail/text.hpp"

namespace colourconv {
namespace {

// f applied to |x|, the sign put back: the mirrored extension.
template <typename F>
double mirrored(double x, F f) noexcept {
  return std::copysign(f(std::abs(x)), x);
}

// ITU-R BT.2020-2 constants at double precision, so the segments meet.
constexpr double kAlpha2020 = 1.09929682680944;
constexpr double kBeta2020 = 0.018053968510807;

// Rec.709/Rec.2020 camera OETF: 4.5 L below β, α L^0.45 − (α − 1) above. The
// inverse switches at 4.5 β, the end of the linear segment.
double camera_OETF(double L, double alpha, double beta) noexcept {
  return mirrored(
      L, [=](double a) { return a < beta ? 4.5 * a : alpha * std::pow(a, 0.45) - (alpha - 1); });
}
double camera_OETF_inverse(double E, double alpha, double beta) noexcept {
  return mirrored(E, [=](double a) {
    return a < 4.5 * beta ? a / 4.5 : std::pow((a + (alpha - 1)) / alpha, 1 / 0.45);
  });
}

// SMPTE ST 2084 constants.
constexpr double kPQ_m1 = 2610.0 / 16384.0;
constexpr double kPQ_m2 = 2523.0 / 4096.0 * 128.0;
constexpr double kPQ_c1 = 3424.0 / 4096.0;
constexpr double kPQ_c2 = 2413.0 / 4096.0 * 32.0;
constexpr double kPQ_c3 = 2392.0 / 4096.0 * 32.0;

// ITU-R BT.2100 HLG constants in their analytical form.
constexpr double kHLG_a = 0.17883277;
const double kHLG_b = 1 - 4 * kHLG_a;
const double kHLG_c = 0.5 - kHLG_a * std::log(4 * kHLG_a);

struct Named {
  TransferKind kind;
  const char* name;
};
constexpr Named kNames[] = {
    {TransferKind::linear, "linear"},
    {TransferKind::sRGB, "srgb"},
    {TransferKind::BT1886, "bt1886"},
    {TransferKind::rec709_OETF, "rec709-oetf"},
    {TransferKind::rec2020_OETF, "rec2020-oetf"},
    {TransferKind::adobe_RGB, "adobe-rgb"},
    {TransferKind::ProPhoto, "prophoto"},
    {TransferKind::Lstar, "lstar"},
    {TransferKind::PQ, "pq"},
    {TransferKind::HLG, "hlg"},
};

constexpr double kMinGamma = 0.1;
constexpr double kMaxGamma = 10;

}  // namespace

double sRGB_encode(double L) noexcept {
  // 1.055 p − 0.055 written as 1.055 (p − 1) + 1, which is exactly 1 at p = 1
  // (1.055 − 0.055 rounds to 1 − 2⁻⁵³ in double).
  return mirrored(L, [](double a) {
    return a <= 0.0031308 ? 12.92 * a : 1.055 * (std::pow(a, 1 / 2.4) - 1) + 1;
  });
}

double sRGB_decode(double V) noexcept {
  return mirrored(
      V, [](double a) { return a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4); });
}

double BT1886_encode(double L) noexcept {
  return gamma_encode(L, 2.4);
}
double BT1886_decode(double V) noexcept {
  return gamma_decode(V, 2.4);
}

double rec709_OETF(double L) noexcept {
  return camera_OETF(L, 1.099, 0.018);
}
double rec709_OETF_inverse(double E) noexcept {
  return camera_OETF_inverse(E, 1.099, 0.018);
}
double rec2020_OETF(double L) noexcept {
  return camera_OETF(L, kAlpha2020, kBeta2020);
}
double rec2020_OETF_inverse(double E) noexcept {
  return camera_OETF_inverse(E, kAlpha2020, kBeta2020);
}

double gamma_encode(double L, double gamma) noexcept {
  return mirrored(L, [=](double a) { return std::pow(a, 1 / gamma); });
}
double gamma_decode(double V, double gamma) noexcept {
  return mirrored(V, [=](double a) { return std::pow(a, gamma); });
}

double adobe_RGB_encode(double L) noexcept {
  return gamma_encode(L, 563.0 / 256.0);
}
double adobe_RGB_decode(double V) noexcept {
  return gamma_decode(V, 563.0 / 256.0);
}

double ProPhoto_encode(double L) noexcept {
  return mirrored(L, [](double a) { return a < 1.0 / 512 ? 16 * a : std::pow(a, 1 / 1.8); });
}
double ProPhoto_decode(double V) noexcept {
  return mirrored(V, [](double a) { return a < 16.0 / 512 ? a / 16 : std::pow(a, 1.8); });
}

double Lstar_encode(double Y) noexcept {
  return mirrored(Y, [](double a) { return (116 * CIELAB_f(a) - 16) / 100; });
}
double Lstar_decode(double V) noexcept {
  return mirrored(V, [](double a) { return CIELAB_f_inverse((100 * a + 16) / 116); });
}

double PQ_encode(double Y) noexcept {
  return mirrored(Y, [](double a) {
    const double p = std::pow(a, kPQ_m1);
    return std::pow((kPQ_c1 + kPQ_c2 * p) / (1 + kPQ_c3 * p), kPQ_m2);
  });
}
double PQ_decode(double N) noexcept {
  return mirrored(N, [](double a) {
    const double V = std::pow(a, 1 / kPQ_m2);
    return std::pow(std::max(V - kPQ_c1, 0.0) / (kPQ_c2 - kPQ_c3 * V), 1 / kPQ_m1);
  });
}

double HLG_OETF(double E) noexcept {
  return mirrored(E, [](double a) {
    return a <= 1.0 / 12 ? std::sqrt(3 * a) : kHLG_a * std::log(12 * a - kHLG_b) + kHLG_c;
  });
}
double HLG_OETF_inverse(double V) noexcept {
  return mirrored(V, [](double a) {
    return a <= 0.5 ? a * a / 3 : (std::exp((a - kHLG_c) / kHLG_a) + kHLG_b) / 12;
  });
}

double TransferFunction::encode(double x) const noexcept {
  switch (kind_) {
    case TransferKind::linear:
      return x;
    case TransferKind::sRGB:
      return sRGB_encode(x);
    case TransferKind::BT1886:
      return BT1886_encode(x);
    case TransferKind::rec709_OETF:
      return rec709_OETF(x);
    case TransferKind::rec2020_OETF:
      return rec2020_OETF(x);
    case TransferKind::gamma:
      return gamma_encode(x, gamma_);
    case TransferKind::adobe_RGB:
      return adobe_RGB_encode(x);
    case TransferKind::ProPhoto:
      return ProPhoto_encode(x);
    case TransferKind::Lstar:
      return Lstar_encode(x);
    case TransferKind::PQ:
      return PQ_encode(x);
    case TransferKind::HLG:
      return HLG_OETF(x);
  }
  return x;
}

double TransferFunction::decode(double x) const noexcept {
  switch (kind_) {
    case TransferKind::linear:
      return x;
    case TransferKind::sRGB:
      return sRGB_decode(x);
    case TransferKind::BT1886:
      return BT1886_decode(x);
    case TransferKind::rec709_OETF:
      return rec709_OETF_inverse(x);
    case TransferKind::rec2020_OETF:
      return rec2020_OETF_inverse(x);
    case TransferKind::gamma:
      return gamma_decode(x, gamma_);
    case TransferKind::adobe_RGB:
      return adobe_RGB_decode(x);
    case TransferKind::ProPhoto:
      return ProPhoto_decode(x);
    case TransferKind::Lstar:
      return Lstar_decode(x);
    case TransferKind::PQ:
      return PQ_decode(x);
    case TransferKind::HLG:
      return HLG_OETF_inverse(x);
  }
  return x;
}

std::string TransferFunction::name() const {
  if (kind_ == TransferKind::gamma) return fmt::format("gamma:{}", gamma_);
  for (const Named& n : kNames)
    if (n.kind == kind_) return n.name;
  return "?";
}

std::vector<std::string> TransferFunction::names() {
  std::vector<std::string> out;
  for (const Named& n : kNames) out.emplace_back(n.name);
  out.emplace_back("gamma:G");
  return out;
}

Result<TransferFunction> TransferFunction::by_name(std::string_view name) {
  const std::string n = detail::lower(name);
  for (const Named& k : kNames)
    if (n == k.name) return TransferFunction(k.kind);
  std::string_view number = n;
  if (number.rfind("gamma:", 0) == 0) number.remove_prefix(6);
  if (const std::optional<double> g = detail::parse_number(number)) {
    if (*g >= kMinGamma && *g <= kMaxGamma) return pure_gamma(*g);
    return Error{fmt::format("gamma {} out of range; expected {}–{}", *g, kMinGamma, kMaxGamma)};
  }
  return Error{
      fmt::format("unknown transfer function '{}'; expected linear, srgb, bt1886, "
                  "rec709-oetf, rec2020-oetf, adobe-rgb, prophoto, lstar, pq, hlg or "
                  "gamma:G",
                  name)};
}

}  // namespace colourconv
