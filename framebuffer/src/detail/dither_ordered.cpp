// The ordered-dithering engine: each pixel on its own, against the
// threshold of its place in the mask or screen (dither.hpp gives the rule).
#include <algorithm>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "detail/dither_engines.hpp"
#include "detail/strips.hpp"

namespace colourconv::fb::detail {

ThresholdRows::ThresholdRows(const ThresholdMask& mask)
    : width_(static_cast<std::size_t>(mask.width)), height_(static_cast<std::size_t>(mask.height)) {
  table_.resize(width_ * height_);
  for (std::size_t y = 0; y < height_; ++y)
    for (std::size_t x = 0; x < width_; ++x)
      table_[y * width_ + x] = mask.threshold(static_cast<int>(x), static_cast<int>(y));
}

ThresholdRows::ThresholdRows(ClusteredDotScreen screen) : screen_(std::move(screen)) {}

ThresholdRows::ThresholdRows(float constant) : table_{constant} {}

void ThresholdRows::fill(std::size_t y, float* t, std::size_t width) const noexcept {
  if (screen_) {
    for (std::size_t x = 0; x < width; ++x)
      t[x] = screen_->threshold(static_cast<int>(x), static_cast<int>(y));
    return;
  }
  const float* row = table_.data() + (y % height_) * width_;
  for (std::size_t x0 = 0; x0 < width; x0 += width_) {
    const std::size_t n = std::min(width_, width - x0);
    std::copy(row, row + n, t + x0);
  }
}

namespace {

// Level k, or k + 1 when the fraction f of the way from level k to k + 1 is
// above the threshold: threshold_mask.hpp's rule, q = ⌈s − t⌉ for evenly
// spaced levels, between the levels that are really there.
inline int ordered_level(const LevelSet& set, float v, float t) noexcept {
  const int k = set.below(v);
  if (k + 1 >= set.size()) return k;
  const float f = (v - set.value(k)) * set.inverse_gap(k);
  return k + (f > t ? 1 : 0);
}

template <int C>
void levels_row(const EnginePlan& plan, const float* in, const float* t, std::uint16_t* out,
                std::size_t w) noexcept {
  const LevelSet* set[C];
  for (int c = 0; c < C; ++c) set[c] = &plan.levels[static_cast<std::size_t>(c)];
  for (std::size_t x = 0; x < w; ++x)
    for (int c = 0; c < C; ++c) {
      const std::size_t i = x * C + static_cast<std::size_t>(c);
      out[i] = static_cast<std::uint16_t>(ordered_level(*set[c], in[i], t[x]));
    }
}

// Two levels: ordered_level() without the search, f = (v − lo)/(hi − lo)
// (inputs are within the levels, 0–1).
template <int C>
void two_levels_row(const EnginePlan& plan, const float* in, const float* t, std::uint16_t* out,
                    std::size_t w) noexcept {
  float lo[C], inverse[C];
  for (int c = 0; c < C; ++c) {
    const LevelSet& s = plan.levels[static_cast<std::size_t>(c)];
    lo[c] = s.value(0), inverse[c] = s.inverse_gap(0);
  }
  for (std::size_t x = 0; x < w; ++x)
    for (int c = 0; c < C; ++c) {
      const std::size_t i = x * C + static_cast<std::size_t>(c);
      out[i] = (in[i] - lo[c]) * inverse[c] > t[x] ? 1 : 0;
    }
}

void palette_row(const PaletteLevels& p, float spread, const float* in, const float* t,
                 std::uint8_t* out, std::size_t w) noexcept {
  for (std::size_t x = 0; x < w; ++x) {
    const float shift = (0.5f - t[x]) * spread;
    const float* v = in + 3 * x;
    const auto r = static_cast<std::uint8_t>(p.code8.nearest(v[0] + shift));
    const auto g = static_cast<std::uint8_t>(p.code8.nearest(v[1] + shift));
    const auto b = static_cast<std::uint8_t>(p.code8.nearest(v[2] + shift));
    out[x] = p.nearest8(r, g, b);
  }
}

}  // namespace

Result<bool> run_ordered(const RowSource& source_plan, const RowSink& sink_plan,
                         const EnginePlan& plan, const ThresholdRows& thresholds, float spread,
                         unsigned threads) {
  const std::size_t w = source_plan.width(), h = source_plan.height();
  const std::size_t C = static_cast<std::size_t>(plan.channels);
  bool two = true;
  for (std::size_t c = 0; c < C; ++c) two = two && plan.levels[c].size() == 2;
  // Every pixel is on its own: strips of rows run on the workers, each with
  // its own source and sink (they hold row buffers). A failure (an index
  // beyond the palette) is reported for the first failing row.
  const std::size_t rows_per_strip = strip_rows(w);
  const std::size_t strips = (h + rows_per_strip - 1) / rows_per_strip;
  std::mutex failure_mutex;
  std::optional<std::pair<std::size_t, Error>> failure;
  run_strips(strips, threads, [&](std::size_t begin, std::size_t end) {
    RowSource source = source_plan;
    RowSink sink = sink_plan;
    std::vector<float> wanted(w * C), alpha(source.has_alpha() ? w : 0), t(w);
    std::vector<std::uint16_t> levels(plan.palette ? 0 : w * C);
    std::vector<std::uint8_t> indices(plan.palette ? w : 0);
    for (std::size_t y = begin * rows_per_strip; y < std::min(h, end * rows_per_strip); ++y) {
      Result<bool> ok = source.read(y, wanted.data(), alpha.empty() ? nullptr : alpha.data());
      if (!ok) {
        const std::lock_guard lock(failure_mutex);
        if (!failure || y < failure->first) failure.emplace(y, ok.error());
        return;
      }
      thresholds.fill(y, t.data(), w);
      if (plan.palette) {
        palette_row(*plan.palette, spread, wanted.data(), t.data(), indices.data(), w);
        sink.write_indices(y, indices.data());
        continue;
      }
      if (two && C == 1)
        two_levels_row<1>(plan, wanted.data(), t.data(), levels.data(), w);
      else if (two)
        two_levels_row<3>(plan, wanted.data(), t.data(), levels.data(), w);
      else if (C == 1)
        levels_row<1>(plan, wanted.data(), t.data(), levels.data(), w);
      else
        levels_row<3>(plan, wanted.data(), t.data(), levels.data(), w);
      sink.write_levels(y, levels.data(), alpha.empty() ? nullptr : alpha.data());
    }
  });
  if (failure) return failure->second;
  return true;
}

}  // namespace colourconv::fb::detail
