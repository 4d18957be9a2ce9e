// The ordered-dithering engine: each pixel on its own, against the
// threshold of its place in the mask or screen (dither.hpp gives the rule).
#include <algorithm>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "detail/dither_engines.hpp"
#include "detail/strips.hpp"
#include "detail/threshold_kernels.hpp"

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

// Two levels a channel between byte images of one layout, tabulated: for
// mask row r, byte i of a row (pixel x = i / C, channel c = i % C), the
// largest code whose level is 0 — two_levels_row's rule, (v − lo)·(1/gap)
// > t, over the source's working value v of each code, nondecreasing in
// the code (checked), so the level is 0 up to that code and 1 above — and
// the codes the sink writes for the two levels.
struct OrderedBytes {
  std::size_t row_bytes = 0, period = 1;
  std::vector<std::uint8_t> boundary;   // period × row_bytes
  std::vector<std::uint8_t> low, high;  // row_bytes
};

std::optional<OrderedBytes> ordered_bytes(const RowSource& source, const RowSink& sink,
                                          const EnginePlan& plan, const ThresholdRows& thresholds) {
  const PixelFormat& f = source.format();
  const std::size_t C = static_cast<std::size_t>(plan.channels);
  const bool layout = (f == formats::RGB888 && C == 3) || (f == formats::GREY8 && C == 1);
  if (!layout || plan.palette || source.has_alpha() || sink.format() != f ||
      source.channels() != plan.channels || thresholds.period_rows() == 0)
    return std::nullopt;
  const std::size_t w = source.width(), period = thresholds.period_rows();
  // Tables beyond 16 MiB are not worth it for a mask that tall.
  if (period * C * w > (std::size_t{16} << 20)) return std::nullopt;
  float lo[3], inverse[3];
  const std::array<float, 256>* values[3];
  for (std::size_t c = 0; c < C; ++c) {
    const LevelSet& set = plan.levels[c];
    values[c] = source.domain_values(c);
    if (set.size() != 2 || !values[c] || set.code(0) > 255 || set.code(1) > 255)
      return std::nullopt;
    for (std::size_t k = 1; k < 256; ++k)
      if (!((*values[c])[k] >= (*values[c])[k - 1])) return std::nullopt;
    lo[c] = set.value(0), inverse[c] = set.inverse_gap(0);
  }
  OrderedBytes b;
  b.row_bytes = C * w, b.period = period;
  b.boundary.resize(period * b.row_bytes);
  b.low.resize(b.row_bytes), b.high.resize(b.row_bytes);
  for (std::size_t i = 0; i < b.row_bytes; ++i) {
    b.low[i] = static_cast<std::uint8_t>(plan.levels[i % C].code(0));
    b.high[i] = static_cast<std::uint8_t>(plan.levels[i % C].code(1));
  }
  // Each (row, column of the mask, channel) once, then tiled along the row.
  const std::size_t columns = std::min(w, thresholds.period_columns());
  std::vector<float> t(columns);
  for (std::size_t r = 0; r < period; ++r) {
    thresholds.fill(r, t.data(), columns);
    std::uint8_t* row = b.boundary.data() + r * b.row_bytes;
    for (std::size_t i = 0; i < C * columns; ++i) {
      const std::size_t c = i % C;
      const auto level_one = [&](int k) {
        return ((*values[c])[static_cast<std::size_t>(k)] - lo[c]) * inverse[c] > t[i / C];
      };
      // Code 0 at level 1 cannot be written as a boundary: the general path.
      if (level_one(0)) return std::nullopt;
      int zero = 0, one = 256;  // level(zero) = 0; level(one) = 1, or one = 256
      while (one - zero > 1) {
        const int mid = (zero + one) / 2;
        (level_one(mid) ? one : zero) = mid;
      }
      row[i] = static_cast<std::uint8_t>(zero);
    }
    for (std::size_t i = C * columns; i < b.row_bytes; ++i) row[i] = row[i - C * columns];
  }
  return b;
}

using RowFailure = std::optional<std::pair<std::size_t, Error>>;

// Every pixel is on its own: strips of rows run on the workers.
// `strip(first, last)` does rows [first, last) and gives the row that
// failed and its error (an index beyond the palette, a streamed row that
// could not be read), or nothing; the failure reported is the first
// failing row's, whatever the thread count.
template <class Strip>
Result<bool> run_row_strips(std::size_t w, std::size_t h, unsigned threads, Strip strip) {
  const std::size_t rows_per_strip = strip_rows(w);
  const std::size_t strips = (h + rows_per_strip - 1) / rows_per_strip;
  std::mutex failure_mutex;
  RowFailure failure;
  run_strips(strips, threads, [&](std::size_t begin, std::size_t end) {
    RowFailure f = strip(begin * rows_per_strip, std::min(h, end * rows_per_strip));
    if (!f) return;
    const std::lock_guard lock(failure_mutex);
    if (!failure || f->first < failure->first) failure = std::move(f);
  });
  if (failure) return failure->second;
  return true;
}

}  // namespace

Result<bool> run_ordered(const RowSource& source_plan, const RowSink& sink_plan,
                         const EnginePlan& plan, const ThresholdRows& thresholds, float spread,
                         unsigned threads, const SimdTarget* simd) {
  const std::size_t w = source_plan.width(), h = source_plan.height();
  const std::size_t C = static_cast<std::size_t>(plan.channels);
  if (simd)
    if (const std::optional<OrderedBytes> bytes =
            ordered_bytes(source_plan, sink_plan, plan, thresholds)) {
      const ThresholdBytesKernel kernel = find_threshold_bytes_kernel(*simd).kernel;
      return run_row_strips(w, h, threads, [&](std::size_t first, std::size_t last) -> RowFailure {
        for (std::size_t y = first; y < last; ++y) {
          const Result<const std::byte*> row = source_plan.row_bytes(y);
          if (!row) return std::pair(y, row.error());
          kernel(reinterpret_cast<const std::uint8_t*>(*row),
                 bytes->boundary.data() + (y % bytes->period) * bytes->row_bytes, bytes->low.data(),
                 bytes->high.data(), reinterpret_cast<std::uint8_t*>(sink_plan.row(y)),
                 bytes->row_bytes);
          sink_plan.row_written(y);
        }
        return std::nullopt;
      });
    }
  bool two = true;
  for (std::size_t c = 0; c < C; ++c) two = two && plan.levels[c].size() == 2;
  // Each strip with its own source and sink (they hold row buffers).
  return run_row_strips(w, h, threads, [&](std::size_t first, std::size_t last) -> RowFailure {
    RowSource source = source_plan;
    RowSink sink = sink_plan;
    std::vector<float> wanted(w * C), alpha(source.has_alpha() ? w : 0), t(w);
    std::vector<std::uint16_t> levels(plan.palette ? 0 : w * C);
    std::vector<std::uint8_t> indices(plan.palette ? w : 0);
    for (std::size_t y = first; y < last; ++y) {
      Result<bool> ok = source.read(y, wanted.data(), alpha.empty() ? nullptr : alpha.data());
      if (!ok) return std::pair(y, ok.error());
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
    return std::nullopt;
  });
}

}  // namespace colourconv::fb::detail
