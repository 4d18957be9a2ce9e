#include "detail/simd_targets.hpp"

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <cctype>

namespace colourconv::fb::detail {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// How far up SimdLevel a target is: the fallback 0, below AVX2 1, AVX2 2,
// above it 3. Arm's targets count as x86's of their width.
int rank(std::int64_t t) noexcept {
  if (t & (HWY_EMU128 | HWY_SCALAR)) return 0;
#if HWY_ARCH_X86
  if (t & (HWY_SSSE3 | HWY_SSE4)) return 1;
  if (t & HWY_AVX2) return 2;
  return 3;
#else
  return 2;
#endif
}

}  // namespace

std::vector<SimdTarget> available_simd_targets() {
  std::vector<SimdTarget> out;
  // Highway lists the targets from the best (lowest bit) down.
  for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
    out.push_back({t, lower(hwy::TargetName(t))});
  return out;
}

SimdTarget simd_target_for(SimdLevel level) {
  const std::vector<SimdTarget> targets = available_simd_targets();
  const int most = level == SimdLevel::Scalar ? 0 : level == SimdLevel::AVX2 ? 2 : 3;
  for (const SimdTarget& t : targets)
    if (rank(t.bits) <= most) return t;
  return targets.back();
}

std::size_t dispatch_index(std::int64_t target) noexcept {
  // As hwy::ChosenTarget::GetIndex numbers the table: the dynamic targets by
  // their bit, the fallback after them.
  const auto shifted = static_cast<std::uint64_t>(HWY_CHOSEN_TARGET_SHIFT(target));
  if (shifted == 0) return HWY_MAX_DYNAMIC_TARGETS + 1;
  return hwy::Num0BitsBelowLS1Bit_Nonzero64(shifted);
}

std::string kernel_name(std::initializer_list<std::string_view> parts, const SimdTarget& target) {
  // Built with += (g++ 12 reports a false -Wrestrict in operator+ chains).
  std::string name;
  for (const std::string_view part : parts) {
    if (!name.empty()) name += '-';
    name += lower(part);
  }
  name += '/';
  name += target.name;
  return name;
}

}  // namespace colourconv::fb::detail
