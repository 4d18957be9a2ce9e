// Every float from 2⁻³⁰ to 16 through PiecewiseCubicTransfer for every
// curve and direction: within 2·10⁻⁷ relative of the double
// TransferFunction, and float(f(x)) exactly where a segment is marked
// (piecewise_cubic_transfer.hpp). The colour tests run a stride of it.
// Label `slow`.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "colour/models/piecewise_cubic_transfer_check.hpp"

namespace colourconv {
namespace {

class EveryFloat : public testing::TestWithParam<test::CurveCase> {};

TEST_P(EveryFloat, WithinTheBound) {
  const test::CurveCase& c = GetParam();
  const test::Agreement a = test::check_floats(c, std::bit_cast<std::uint32_t>(0x1p-30f),
                                               std::bit_cast<std::uint32_t>(16.0f), 1);
  EXPECT_LE(a.worst_relative, test::kPiecewiseCubicBound) << c.name << " at x = " << a.worst_x;
  EXPECT_EQ(a.unmatched_outside, 0u) << c.name;
  std::printf("%s: largest relative error %.3g at %.9g over %llu floats\n", c.name.c_str(),
              a.worst_relative, a.worst_x, static_cast<unsigned long long>(a.checked));
}

INSTANTIATE_TEST_SUITE_P(, EveryFloat, testing::ValuesIn(test::every_curve_case()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace colourconv
