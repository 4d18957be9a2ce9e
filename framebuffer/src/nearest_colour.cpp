#include "colourconv/fb/nearest_colour.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "colourconv/name_table.hpp"
#include "detail/kd_tree.hpp"
#include "detail/match_coordinates.hpp"

namespace colourconv::fb {

Result<MatchSpace> match_space_by_name(std::string_view name) {
  static constexpr NameTable<MatchSpace, 3> kSpaces{"matching space",
                                                    {{{"lab", MatchSpace::CIELAB},
                                                      {"oklab", MatchSpace::OKLab},
                                                      {"cielab", MatchSpace::CIELAB, true}}}};
  return kSpaces.parse(name);
}

namespace {

using detail::Point3;

// The 8-bit table: 2^18 cells of 4×4×4 colours, each cell's 64 results
// stored together (one cache line).
constexpr std::uint32_t kCellCount = 1u << 18, kCellColours = 64;
enum CellState : std::uint8_t { kEmpty = 0, kFilling = 1, kReady = 2 };

constexpr std::uint32_t cell_of(std::uint8_t r, std::uint8_t g, std::uint8_t b) noexcept {
  return static_cast<std::uint32_t>(r >> 2) << 12 | static_cast<std::uint32_t>(g >> 2) << 6 |
         static_cast<std::uint32_t>(b >> 2);
}
constexpr std::uint32_t slot_of(std::uint8_t r, std::uint8_t g, std::uint8_t b) noexcept {
  return static_cast<std::uint32_t>(r & 3) << 4 | static_cast<std::uint32_t>(g & 3) << 2 |
         static_cast<std::uint32_t>(b & 3);
}
constexpr std::uint32_t pack(std::uint8_t r, std::uint8_t g, std::uint8_t b) noexcept {
  return static_cast<std::uint32_t>(r) << 16 | static_cast<std::uint32_t>(g) << 8 | b;
}

}  // namespace

struct NearestColour::Plan {
  Plan(const Palette& palette, const RgbSpace& space, MatchSpace match)
      : coordinates(space, match) {
    for (std::size_t i = 0; i < palette.size(); ++i) {
      const Rgba8& e = palette[i];
      entries.push_back(coordinates.from8(e.r, e.g, e.b));
      packed.push_back(pack(e.r, e.g, e.b));
      exact.push_back(pack(e.r, e.g, e.b) << 8 | static_cast<std::uint32_t>(i));
    }
    // (colour, index) sorted: the first of equal colours is the lowest index.
    std::sort(exact.begin(), exact.end());
    for (int k = 0; k < 3; ++k) soa[k].resize(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i)
      for (int k = 0; k < 3; ++k) soa[k][i] = entries[i][k];
    tree = detail::KdTree(entries);
    if (!entries.empty()) {
      results.reset(new (std::nothrow) std::uint8_t[std::size_t{kCellCount} * kCellColours]);
      if (results) state.reset(new (std::nothrow) std::atomic<std::uint8_t>[kCellCount]());
      if (!state) results.reset();
    }
  }

  // Rule 1: an entry of exactly this colour, lowest index; -1 if none.
  int exact_match(std::uint8_t r, std::uint8_t g, std::uint8_t b) const noexcept {
    const std::uint32_t key = pack(r, g, b) << 8;
    const auto it = std::lower_bound(exact.begin(), exact.end(), key);
    if (it != exact.end() && (*it >> 8) == (key >> 8)) return static_cast<int>(*it & 0xFF);
    return -1;
  }

  std::uint8_t search(const Point3& q) const noexcept {
    const bool finite = std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]);
    const detail::NearestPoint p =
        finite ? tree.nearest(q) : detail::brute_force_nearest(entries, q);
    return static_cast<std::uint8_t>(p.index);
  }

  // Without the table: rule 1, then the k-d tree.
  std::uint8_t direct8(std::uint8_t r, std::uint8_t g, std::uint8_t b) const noexcept {
    const int e = exact_match(r, g, b);
    if (e >= 0) return static_cast<std::uint8_t>(e);
    return search(coordinates.from8(r, g, b));
  }

  std::uint8_t nearest8(std::uint8_t r, std::uint8_t g, std::uint8_t b) const noexcept {
    if (entries.empty()) return 0;
    if (!state) return direct8(r, g, b);
    const std::uint32_t cell = cell_of(r, g, b);
    std::atomic<std::uint8_t>& s = state[cell];
    std::uint8_t st = s.load(std::memory_order_acquire);
    if (st == kEmpty) {
      if (s.compare_exchange_strong(st, kFilling, std::memory_order_acq_rel,
                                    std::memory_order_acquire)) {
        fill(cell);
        s.store(kReady, std::memory_order_release);
        st = kReady;
      }
    }
    if (st == kReady) return results[std::size_t{cell} * kCellColours + slot_of(r, g, b)];
    return direct8(r, g, b);  // another thread is filling this cell
  }

  // Resolves the 64 colours of a cell (see the header for why the candidate
  // list cannot lose the winner of any of them).
  void fill(std::uint32_t cell) const noexcept {
    const auto r0 = static_cast<std::uint8_t>((cell >> 12) << 2);
    const auto g0 = static_cast<std::uint8_t>(((cell >> 6) & 63) << 2);
    const auto b0 = static_cast<std::uint8_t>((cell & 63) << 2);
    Point3 q[kCellColours];
    coordinates.from8_cell(r0, g0, b0, q);
    Point3 lo = q[0], hi = q[0];
    for (std::uint32_t i = 1; i < kCellColours; ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], q[i][k]);
        hi[k] = std::max(hi[k], q[i][k]);
      }
    std::uint8_t* out = &results[std::size_t{cell} * kCellColours];
    const bool finite =
        std::all_of(lo.begin(), lo.end(), [](float v) { return std::isfinite(v); }) &&
        std::all_of(hi.begin(), hi.end(), [](float v) { return std::isfinite(v); });
    if (!finite) {  // not for a real RGB space; kept exact all the same
      for (std::uint32_t i = 0; i < kCellColours; ++i)
        out[i] = direct8(static_cast<std::uint8_t>(r0 + (i >> 4)),
                         static_cast<std::uint8_t>(g0 + ((i >> 2) & 3)),
                         static_cast<std::uint8_t>(b0 + (i & 3)));
      return;
    }
    // Least and greatest squared distance from each entry to the box, with
    // the same float operations as the distance itself (0 + x is x, so the
    // sums are (g0² + g1²) + g2² exactly as there).
    const std::size_t n = entries.size();
    float least[Palette::kMaxEntries], greatest[Palette::kMaxEntries];
    std::fill_n(least, n, 0.0f);
    std::fill_n(greatest, n, 0.0f);
    for (int k = 0; k < 3; ++k) {
      const float* e = soa[k].data();
      const float l = lo[k], h = hi[k];
      for (std::size_t i = 0; i < n; ++i) {
        // l − e when e < l, e − h when e > h, else 0 (both differences ≤ 0).
        const float gap = std::max(std::max(l - e[i], e[i] - h), 0.0f);
        const float far = std::max(std::abs(e[i] - l), std::abs(e[i] - h));
        least[i] += gap * gap;
        greatest[i] += far * far;
      }
    }
    const float threshold = *std::min_element(greatest, greatest + n);
    // The candidates, in index order, their coordinates gathered.
    std::uint8_t candidates[Palette::kMaxEntries];
    float cx[Palette::kMaxEntries], cy[Palette::kMaxEntries], cz[Palette::kMaxEntries];
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (least[i] <= threshold) {
        candidates[count] = static_cast<std::uint8_t>(i);
        cx[count] = soa[0][i], cy[count] = soa[1][i], cz[count] = soa[2][i];
        ++count;
      }
    // Rule 2 for each colour: the first candidate of least distance. The
    // colours are the vector lanes (GCC vector extensions, four floats: the
    // baseline SSE width), candidates in index order with a strict < keeping
    // the first; the float operations are those of the distance above.
    using Lanes = float __attribute__((vector_size(16)));
    using IndexLanes = std::int32_t __attribute__((vector_size(16)));
    constexpr std::uint32_t kVectors = kCellColours / 4;
    Lanes qx[kVectors], qy[kVectors], qz[kVectors], best_d[kVectors];
    IndexLanes best[kVectors];
    for (std::uint32_t v = 0; v < kVectors; ++v) {
      for (std::uint32_t l = 0; l < 4; ++l)
        qx[v][l] = q[4 * v + l][0], qy[v][l] = q[4 * v + l][1], qz[v][l] = q[4 * v + l][2];
      best_d[v] = Lanes{} + std::numeric_limits<float>::infinity();
      best[v] = IndexLanes{};
    }
    for (std::size_t c = 0; c < count; ++c) {
      const float ex = cx[c], ey = cy[c], ez = cz[c];
      const std::int32_t index = candidates[c];
      for (std::uint32_t v = 0; v < kVectors; ++v) {
        const Lanes d0 = ex - qx[v], d1 = ey - qy[v], d2 = ez - qz[v];
        const Lanes d = d0 * d0 + d1 * d1 + d2 * d2;
        const IndexLanes closer = d < best_d[v];
        best_d[v] = closer ? d : best_d[v];
        best[v] = closer ? index : best[v];
      }
    }
    for (std::uint32_t i = 0; i < kCellColours; ++i)
      out[i] = static_cast<std::uint8_t>(best[i / 4][i % 4]);
    // Rule 1 overrides: entries of exactly a colour of this cell (always
    // candidates, at distance 0 from the box), the lowest index written last.
    for (std::size_t c = count; c-- > 0;) {
      const std::uint32_t e = packed[candidates[c]];
      const auto r = static_cast<std::uint8_t>(e >> 16), g = static_cast<std::uint8_t>(e >> 8),
                 b = static_cast<std::uint8_t>(e);
      if (cell_of(r, g, b) == cell) out[slot_of(r, g, b)] = candidates[c];
    }
  }

  detail::MatchCoordinates coordinates;
  std::vector<Point3> entries;
  std::vector<std::uint32_t> packed;  // entry colours, r << 16 | g << 8 | b
  std::vector<std::uint32_t> exact;   // packed << 8 | index, sorted
  std::vector<float> soa[3];
  detail::KdTree tree;
  std::unique_ptr<std::uint8_t[]> results;             // written once per cell, then read
  std::unique_ptr<std::atomic<std::uint8_t>[]> state;  // CellState per cell
};

NearestColour::NearestColour(const Palette& palette, const RgbSpace& space, MatchSpace match)
    : plan_(std::make_shared<const Plan>(palette, space, match)) {}

std::array<float, 3> NearestColour::coordinates(float r, float g, float b) const noexcept {
  return plan_->coordinates(r, g, b);
}

std::span<const std::array<float, 3>> NearestColour::entry_coordinates() const noexcept {
  return plan_->entries;
}

std::size_t NearestColour::size() const noexcept {
  return plan_->entries.size();
}

MatchSpace NearestColour::match() const noexcept {
  return plan_->coordinates.match();
}

std::uint8_t NearestColour::nearest8(std::uint8_t r, std::uint8_t g,
                                     std::uint8_t b) const noexcept {
  return plan_->nearest8(r, g, b);
}

std::uint8_t NearestColour::nearest8(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                                     const std::array<float, 3>& coordinates) const noexcept {
  const Plan& p = *plan_;
  if (p.entries.empty()) return 0;
  const int e = p.exact_match(r, g, b);
  return e >= 0 ? static_cast<std::uint8_t>(e) : p.search(coordinates);
}

std::uint8_t NearestColour::nearest(float r, float g, float b) const noexcept {
  std::uint8_t cr, cg, cb;
  if (detail::is_code8(r, cr) && detail::is_code8(g, cg) && detail::is_code8(b, cb))
    return plan_->nearest8(cr, cg, cb);
  if (plan_->entries.empty()) return 0;
  return plan_->search(plan_->coordinates(r, g, b));
}

std::uint8_t NearestColour::nearest_brute_force(float r, float g, float b) const noexcept {
  const Plan& p = *plan_;
  std::uint8_t cr, cg, cb;
  if (detail::is_code8(r, cr) && detail::is_code8(g, cg) && detail::is_code8(b, cb))
    for (std::size_t i = 0; i < p.packed.size(); ++i)
      if (p.packed[i] == pack(cr, cg, cb)) return static_cast<std::uint8_t>(i);
  const Point3 q = p.coordinates(r, g, b);
  std::size_t best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < p.entries.size(); ++i) {
    const float d = detail::squared_distance(p.entries[i], q);
    if (d < best_d) best_d = d, best = i;
  }
  return static_cast<std::uint8_t>(best);
}

}  // namespace colourconv::fb
