#include "colourconv/difference/delta_e.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "colourconv/name_table.hpp"

namespace colourconv {
namespace {

constexpr double kDegreesPerRadian = 180 / std::numbers::pi;

double radians(double degrees) noexcept {
  return degrees / kDegreesPerRadian;
}

// Hue angle in degrees in [0, 360); 0 when a = b = 0 (Sharma et al.'s convention).
double hue_degrees(double b, double a) noexcept {
  if (a == 0 && b == 0) return 0;
  double h = std::atan2(b, a) * kDegreesPerRadian;
  if (h < 0) h += 360;
  return h >= 360 ? h - 360 : h;
}

double pow7(double x) noexcept {
  const double x2 = x * x;
  return x2 * x2 * x2 * x;
}

// 25⁷, the constant of G and R_C.
constexpr double k25To7 = 25.0 * 25 * 25 * 25 * 25 * 25 * 25;

constexpr NameTable<DeltaEMethod, 10> kNames{"colour-difference method",
                                             {{{"76", DeltaEMethod::cie1976},
                                               {"94", DeltaEMethod::cie1994},
                                               {"2000", DeltaEMethod::ciede2000},
                                               {"ok", DeltaEMethod::ok},
                                               {"cie76", DeltaEMethod::cie1976, true},
                                               {"cie1976", DeltaEMethod::cie1976, true},
                                               {"cie94", DeltaEMethod::cie1994, true},
                                               {"cie1994", DeltaEMethod::cie1994, true},
                                               {"ciede2000", DeltaEMethod::ciede2000, true},
                                               {"de2000", DeltaEMethod::ciede2000, true}}}};

}  // namespace

double delta_E_1976(const Lab& a, const Lab& b) noexcept {
  const double dL = a.L - b.L, da = a.a - b.a, db = a.b - b.b;
  return std::sqrt(dL * dL + da * da + db * db);
}

double delta_E_1994(const Lab& reference, const Lab& sample,
                    DeltaE94Application application) noexcept {
  const bool textiles = application == DeltaE94Application::textiles;
  const double kL = textiles ? 2 : 1;
  const double K1 = textiles ? 0.048 : 0.045;
  const double K2 = textiles ? 0.014 : 0.015;
  const double C1 = std::hypot(reference.a, reference.b);
  const double C2 = std::hypot(sample.a, sample.b);
  const double SC = 1 + K1 * C1;
  const double SH = 1 + K2 * C1;
  const double dL = reference.L - sample.L;
  const double dC = C1 - C2;
  const double da = reference.a - sample.a, db = reference.b - sample.b;
  // ΔH² is ≥ 0 in exact arithmetic; rounding can take it just below.
  const double dH2 = std::max(da * da + db * db - dC * dC, 0.0);
  const double l = dL / kL, c = dC / SC;
  return std::sqrt(l * l + c * c + dH2 / (SH * SH));
}

// Sharma, Wu & Dalal 2005, in the order of their equations.
double delta_E_2000(const Lab& p1, const Lab& p2, double kL, double kC, double kH) noexcept {
  // a', C', h' of each colour.
  const double C1 = std::hypot(p1.a, p1.b), C2 = std::hypot(p2.a, p2.b);
  const double Cbar7 = pow7((C1 + C2) / 2);
  const double G = 0.5 * (1 - std::sqrt(Cbar7 / (Cbar7 + k25To7)));
  const double a1 = (1 + G) * p1.a, a2 = (1 + G) * p2.a;
  const double Cp1 = std::hypot(a1, p1.b), Cp2 = std::hypot(a2, p2.b);
  const double hp1 = hue_degrees(p1.b, a1), hp2 = hue_degrees(p2.b, a2);

  // ΔL', ΔC', Δh' (0 when either chroma is 0), ΔH'.
  const double dLp = p2.L - p1.L;
  const double dCp = Cp2 - Cp1;
  const double CpProduct = Cp1 * Cp2;
  const double dh = hp2 - hp1;
  double dhp = 0;
  if (CpProduct != 0) dhp = dh > 180 ? dh - 360 : dh < -180 ? dh + 360 : dh;
  const double dHp = 2 * std::sqrt(CpProduct) * std::sin(radians(dhp / 2));

  // The means; the hue on the shorter arc, h'1 + h'2 when either chroma is 0.
  const double Lbarp = (p1.L + p2.L) / 2;
  const double Cbarp = (Cp1 + Cp2) / 2;
  const double hsum = hp1 + hp2;
  double hbarp = hsum;
  if (CpProduct != 0) {
    if (std::fabs(hp1 - hp2) <= 180)
      hbarp = hsum / 2;
    else
      hbarp = hsum < 360 ? (hsum + 360) / 2 : (hsum - 360) / 2;
  }

  // The weighting functions and the rotation term.
  const double T = 1 - 0.17 * std::cos(radians(hbarp - 30)) + 0.24 * std::cos(radians(2 * hbarp)) +
                   0.32 * std::cos(radians(3 * hbarp + 6)) -
                   0.20 * std::cos(radians(4 * hbarp - 63));
  const double h275 = (hbarp - 275) / 25;
  const double dTheta = 30 * std::exp(-h275 * h275);
  const double Cbarp7 = pow7(Cbarp);
  const double RC = 2 * std::sqrt(Cbarp7 / (Cbarp7 + k25To7));
  const double L50 = (Lbarp - 50) * (Lbarp - 50);
  const double SL = 1 + 0.015 * L50 / std::sqrt(20 + L50);
  const double SC = 1 + 0.045 * Cbarp;
  const double SH = 1 + 0.015 * Cbarp * T;
  const double RT = -std::sin(radians(2 * dTheta)) * RC;

  const double l = dLp / (kL * SL), c = dCp / (kC * SC), h = dHp / (kH * SH);
  return std::sqrt(l * l + c * c + h * h + RT * c * h);
}

double delta_E_OK(const OKLab& a, const OKLab& b) noexcept {
  const double dL = a.L - b.L, da = a.a - b.a, db = a.b - b.b;
  return std::sqrt(dL * dL + da * da + db * db);
}

Result<DeltaEMethod> delta_e_method_by_name(std::string_view name) {
  return kNames.parse(name);
}

std::string_view name_of(DeltaEMethod method) noexcept {
  return kNames.name(method);
}

std::vector<std::string> delta_e_method_names() {
  return kNames.names();
}

}  // namespace colourconv
