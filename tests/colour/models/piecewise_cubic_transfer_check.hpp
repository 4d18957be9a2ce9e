// The comparison of PiecewiseCubicTransfer with the double TransferFunction
// over a run of floats, shared by the strided test and the exhaustive one.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "colourconv/models/piecewise_cubic_transfer.hpp"

namespace colourconv::test {

// piecewise_cubic_transfer.hpp's promise.
inline constexpr double kPiecewiseCubicBound = 2e-7;

enum class Direction { encode, decode };

struct CurveCase {
  std::string name;
  TransferFunction curve;
  Direction direction;
};

inline std::vector<CurveCase> every_curve_case() {
  std::vector<CurveCase> cases;
  for (const std::string& n : TransferFunction::names()) {
    if (n == "linear" || n.starts_with("gamma")) continue;
    const TransferFunction f = TransferFunction::by_name(n).value();
    std::string id;
    for (char ch : n) id += (ch == '-' ? '_' : ch);
    cases.push_back({id + "_encode", f, Direction::encode});
    cases.push_back({id + "_decode", f, Direction::decode});
  }
  for (double g : {0.1, 2.2, 10.0}) {
    const TransferFunction f = TransferFunction::pure_gamma(g);
    const std::string id = "gamma_" + std::to_string(static_cast<int>(g * 10));
    cases.push_back({id + "_encode", f, Direction::encode});
    cases.push_back({id + "_decode", f, Direction::decode});
  }
  return cases;
}

inline PiecewiseCubicTransfer piecewise(const CurveCase& c) {
  return c.direction == Direction::encode ? PiecewiseCubicTransfer::encoding(c.curve)
                                          : PiecewiseCubicTransfer::decoding(c.curve);
}

inline double reference(const CurveCase& c, float x) {
  return c.direction == Direction::encode ? c.curve.encode(x) : c.curve.decode(x);
}

struct Agreement {
  double worst_relative = 0;
  float worst_x = 0;
  std::uint64_t checked = 0;
  std::uint64_t marked = 0;             // values the double curve served
  std::uint64_t unmatched_outside = 0;  // of those, any that differ from float(f(x))
};

// Positive floats with bits first, first + stride, … below last. Where the
// double value is beyond float's normal range only float(f(x)) is asked.
inline Agreement check_floats(const CurveCase& c, std::uint32_t first, std::uint32_t last,
                              std::uint32_t stride) {
  const PiecewiseCubicTransfer p = piecewise(c);
  Agreement a;
  for (std::uint32_t bits = first; bits < last; bits += stride) {
    const float x = std::bit_cast<float>(bits);
    const double want = reference(c, x);
    const float got = p(x);
    ++a.checked;
    const std::uint32_t s = (bits - PiecewiseCubicTransfer::kLowestBits) >> p.table()->shift;
    const bool marked = std::isnan(p.table()->c1[s]);
    if (marked) ++a.marked;
    if (marked || !(std::abs(want) >= std::numeric_limits<float>::min())) {
      const float f = static_cast<float>(want);
      if (got != f && !(std::isnan(got) && std::isnan(f))) ++a.unmatched_outside;
      continue;
    }
    const double e = std::abs(got - want) / std::abs(want);
    if (!(e <= a.worst_relative)) {
      a.worst_relative = e;
      a.worst_x = x;
    }
  }
  return a;
}

}  // namespace colourconv::test
