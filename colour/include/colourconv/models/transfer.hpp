// Transfer functions: encoded (non-linear) values ↔ linear light, each with
// its exact inverse.
//
// | name          | encode (linear → encoded)                         | source |
// |---------------|---------------------------------------------------|-----------------------------|
// | linear        | identity                                          | | | srgb          | 12.92
// L, L ≤ 0.0031308; 1.055 L^(1/2.4) − 0.055   | IEC 61966-2-1:1999          | | bt1886        |
// L^(1/2.4) (the EOTF with Lw = 1, Lb = 0)          | ITU-R BT.1886-0 (2011)      | | rec709-oetf
// | 4.5 L, L < 0.018; 1.099 L^0.45 − 0.099            | ITU-R BT.709-6              | |
// rec2020-oetf  | 4.5 L, L < β; α L^0.45 − (α − 1), α = 1.09929682680944, β = 0.018053968510807 |
// ITU-R BT.2020-2 | | gamma:G       | L^(1/G)                                           | | |
// adobe-rgb     | L^(256/563)                                       | Adobe RGB (1998) §4.3.1.2   |
// | prophoto      | 16 L, L < 1/512; L^(1/1.8)                        | ISO 22028-2 (ROMM RGB) | |
// lstar         | L*/100 = (116 f(Y) − 16)/100, f as CIELAB        | CIE 15 §8.2.1               |
// | pq            | ((c1 + c2 Y^m1)/(1 + c3 Y^m1))^m2, 1.0 = 10000 cd/m² | SMPTE ST 2084:2014 | |
// hlg           | √(3E), E ≤ 1/12; a ln(12E − b) + c                | ITU-R BT.2100-2 (HLG OETF)  |
// Constants as colour-science implements those standards; PQ: m1 = 2610/16384, m2 = 2523/4096·128,
// c1 = 3424/4096, c2 = 2413/4096·32, c3 = 2392/4096·32; HLG: a = 0.17883277,
// b = 1 − 4a, c = 0.5 − a ln(4a).
//
// rec709 and rec2020 spaces use bt1886 by default (display-referred, as
// colour-managed display tools do); the camera OETFs are there by name.
// Negative values are mirrored (f(−x) = −f(x)), which keeps out-of-gamut
// values invertible. decode(encode(x)) = x to rounding for every function;
// for rec709-oetf and rec2020-oetf the two segments do not meet exactly, so
// encoded values inside the tiny gap (0.081 to 0.0812 for rec709-oetf) decode
// to the linear segment and do not round-trip the other way.
// Examples (colour-science docstrings): sRGB encode(0.18) = 0.4613561…;
// rec709-oetf encode(0.18) = 0.4090077…; prophoto encode(0.18) = 0.3857114…;
// pq encode(0.01) = 0.5080784… (100 cd/m²); hlg encode(0.18/12) = 0.2121320….
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "colourconv/result.hpp"

namespace colourconv {

double sRGB_encode(double linear) noexcept;
double sRGB_decode(double encoded) noexcept;
double BT1886_encode(double linear) noexcept;
double BT1886_decode(double encoded) noexcept;
double rec709_OETF(double linear) noexcept;
double rec709_OETF_inverse(double encoded) noexcept;
double rec2020_OETF(double linear) noexcept;
double rec2020_OETF_inverse(double encoded) noexcept;
double gamma_encode(double linear, double gamma) noexcept;
double gamma_decode(double encoded, double gamma) noexcept;
double adobe_RGB_encode(double linear) noexcept;
double adobe_RGB_decode(double encoded) noexcept;
double ProPhoto_encode(double linear) noexcept;
double ProPhoto_decode(double encoded) noexcept;
double Lstar_encode(double Y) noexcept;
double Lstar_decode(double encoded) noexcept;
double PQ_encode(double Y) noexcept;  // inverse EOTF; Y = 1 is 10000 cd/m²
double PQ_decode(double N) noexcept;  // EOTF
double HLG_OETF(double E) noexcept;   // scene-linear E in 0–1
double HLG_OETF_inverse(double encoded) noexcept;

enum class TransferKind {
  linear,
  sRGB,
  BT1886,
  rec709_OETF,
  rec2020_OETF,
  gamma,
  adobe_RGB,
  ProPhoto,
  Lstar,
  PQ,
  HLG
};

// A transfer function chosen by name, applied by value.
class TransferFunction {
 public:
  constexpr TransferFunction() = default;
  constexpr explicit TransferFunction(TransferKind kind, double gamma = 1)
      : kind_(kind), gamma_(gamma) {}
  static constexpr TransferFunction pure_gamma(double gamma) {
    return TransferFunction(TransferKind::gamma, gamma);
  }

  // "linear", "srgb", "bt1886", "rec709-oetf", "rec2020-oetf", "adobe-rgb",
  // "prophoto", "lstar", "pq", "hlg", "gamma:G" or a bare number G
  // (0.1 ≤ G ≤ 10), case-insensitive.
  static Result<TransferFunction> by_name(std::string_view name);
  static std::vector<std::string> names();

  double encode(double linear) const noexcept;
  double decode(double encoded) const noexcept;

  TransferKind kind() const noexcept { return kind_; }
  double gamma() const noexcept { return gamma_; }
  bool is_linear() const noexcept { return kind_ == TransferKind::linear; }
  std::string name() const;

  friend bool operator==(const TransferFunction&, const TransferFunction&) = default;

 private:
  TransferKind kind_ = TransferKind::linear;
  double gamma_ = 1;  // TransferKind::gamma only
};

}  // namespace colourconv
