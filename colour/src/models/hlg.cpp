#include "colourconv/models/hlg.hpp"

#include <cmath>

#include <fmt/format.h>

#include "colourconv/models/transfer.hpp"

namespace colourconv {
namespace {

// BT.2100 luminance weights of the HLG OOTF (colour-science WEIGHTS_BT2100_HLG).
constexpr double kWeightR = 0.2627, kWeightG = 0.6780, kWeightB = 0.0593;

double luminance(const RGB& c) noexcept {
  return kWeightR * c.R + kWeightG * c.G + kWeightB * c.B;
}

RGB scaled(const RGB& c, double k) noexcept {
  return {k * c.R, k * c.G, k * c.B};
}

}  // namespace

Result<HLGDisplay> check_HLG_display(const HLGDisplay& d) {
  if (!(std::isfinite(d.L_W) && d.L_W > 0))
    return Error{
        fmt::format("HLG display peak L_W = {} cd/m²; expected a finite number > 0", d.L_W)};
  if (!(std::isfinite(d.L_B) && d.L_B >= 0 && d.L_B < d.L_W))
    return Error{fmt::format("HLG display black L_B = {} cd/m²; expected a number in 0 ≤ L_B < {}",
                             d.L_B, d.L_W)};
  const double gamma = HLG_gamma(d);
  if (!(std::isfinite(gamma) && gamma > 0))
    return Error{
        fmt::format("HLG system gamma {} (L_W = {} cd/m²); expected a finite number > 0 (L_W "
                    "above about 1.4 cd/m² when the gamma is not given)",
                    gamma, d.L_W)};
  return d;
}

double HLG_system_gamma(double L_W) noexcept {
  return 1.2 + 0.42 * std::log10(L_W / 1000);
}

double HLG_gamma(const HLGDisplay& d) noexcept {
  return d.gamma ? *d.gamma : HLG_system_gamma(d.L_W);
}

double HLG_black_level_lift(const HLGDisplay& d) noexcept {
  return std::sqrt(3 * std::pow(d.L_B / d.L_W, 1 / HLG_gamma(d)));
}

// F_D = α |Y_S|^(γ−1) E; the factor is 0 where Y_S = 0 and γ < 1 (hlg.hpp).
RGB HLG_OOTF(const RGB& E, const HLGDisplay& d) noexcept {
  const double gamma = HLG_gamma(d);
  const double Y = luminance(E);
  const double k = Y == 0 && gamma < 1 ? 0.0 : d.L_W * std::pow(std::abs(Y), gamma - 1);
  return scaled(E, k);
}

// E = |Y_D / α|^((1−γ)/γ) F_D / α; the factor is 0 where Y_D = 0 and γ > 1.
RGB HLG_OOTF_inverse(const RGB& F, const HLGDisplay& d) noexcept {
  const double gamma = HLG_gamma(d);
  const double Y = luminance(F);
  const double k =
      Y == 0 && gamma > 1 ? 0.0 : std::pow(std::abs(Y / d.L_W), (1 - gamma) / gamma) / d.L_W;
  return scaled(F, k);
}

RGB HLG_EOTF(const RGB& signal, const HLGDisplay& d) noexcept {
  const double beta = HLG_black_level_lift(d);
  auto scene = [beta](double v) { return HLG_OETF_inverse((1 - beta) * v + beta); };
  return HLG_OOTF({scene(signal.R), scene(signal.G), scene(signal.B)}, d);
}

RGB HLG_EOTF_inverse(const RGB& F, const HLGDisplay& d) noexcept {
  const double beta = HLG_black_level_lift(d);
  const RGB E = HLG_OOTF_inverse(F, d);
  auto signal = [beta](double v) { return (HLG_OETF(v) - beta) / (1 - beta); };
  return {signal(E.R), signal(E.G), signal(E.B)};
}

}  // namespace colourconv
