// The error-diffusion engine: one pass over the rows, the kernel unrolled at
// compile time (one instantiation per kernel, scan direction and kind of
// target), no call through a pointer inside a row.
//
// Error storage: rows of float error (the current row's incoming error and
// the two below), each with a margin of kMaxDiffusionReach pixels either
// side, so taps past the left and right edges land in the margin, which is
// never read. A pixel's incoming error is cleared as it is read, so a row's
// store is all zeros again when it serves a later row. Error for the
// current row itself (the taps with dy = 0, at most dx = 1 and 2) is
// carried in registers instead of memory: it is on the critical path from
// one pixel to the next, and a store followed at once by a load of the same
// float would add the store-forwarding latency to every pixel.
//
// Threads: in raster order the rows run as a wavefront (Wavefront below),
// which adds every error in the serial order, so the bytes are the same for
// every thread count; serpentine order is serial.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "colourconv/fb/pipeline.hpp"
#include "detail/dither_engines.hpp"
#include "detail/strips.hpp"

namespace colourconv::fb::detail {

namespace {

// The adjusted value's clamp for levels (dither.hpp: never active for
// levels that include 0 and full scale).
constexpr float kLow = -0.5f, kHigh = 1.5f;

// --- choosing the output for one pixel ------------------------------------------------
// Each takes the adjusted value v (channels), writes its choice and the
// error v − chosen value.

template <int C>
struct TwoLevels {
  using Out = std::uint16_t;
  static constexpr int kChannels = C, kOut = C;
  float mid[C], lo[C], hi[C];
  static float clamp(int, float v) noexcept { return std::clamp(v, kLow, kHigh); }
  void operator()(const float* v, float* e, Out* out) const noexcept {
    for (int c = 0; c < C; ++c) {
      const bool up = v[c] >= mid[c];
      out[c] = up;
      e[c] = v[c] - (up ? hi[c] : lo[c]);
    }
  }
};

template <int C>
struct ManyLevels {
  using Out = std::uint16_t;
  static constexpr int kChannels = C, kOut = C;
  const LevelSet* set[C];
  static float clamp(int, float v) noexcept { return std::clamp(v, kLow, kHigh); }
  void operator()(const float* v, float* e, Out* out) const noexcept {
    for (int c = 0; c < C; ++c) {
      const int k = set[c]->nearest(v[c]);
      out[c] = static_cast<Out>(k);
      e[c] = v[c] - set[c]->value(k);
    }
  }
};

// Palettes (dither.hpp): v is clamped as for levels, the entry is chosen for
// v rounded to the nearest 8-bit code (so within the colour cube), and the
// error carried is that of v clamped to the box the entries span, widened to
// the levels' −½…1½ on the sides where an entry reaches black or full scale:
// error toward a colour beyond every entry could never be paid back, so it
// is dropped, while error past black or white that a black or white entry
// can pay back is kept (dropping it would light the shadows: a flat sRGB 50
// against black and white came out 42 % too light).
struct PaletteChoice {
  using Out = std::uint8_t;
  static constexpr int kChannels = 3, kOut = 1;
  const PaletteLevels* p;
  static float clamp(int, float v) noexcept { return std::clamp(v, kLow, kHigh); }
  void operator()(const float* v, float* e, Out* out) const noexcept {
    const auto r = static_cast<std::uint8_t>(p->code8.nearest(v[0]));
    const auto g = static_cast<std::uint8_t>(p->code8.nearest(v[1]));
    const auto b = static_cast<std::uint8_t>(p->code8.nearest(v[2]));
    const std::uint8_t i = p->nearest8(r, g, b);
    out[0] = i;
    const std::array<float, 3>& entry = p->entries[i];
    for (std::size_t c = 0; c < 3; ++c)
      e[c] = std::clamp(v[c], p->carry_low[c], p->carry_high[c]) - entry[c];
  }
};

// --- one row ------------------------------------------------------------------------------

template <DiffusionKernelId Id>
inline constexpr DiffusionKernel kKernel = kDiffusionKernels[static_cast<std::size_t>(Id)];

constexpr float current_row_weight(const DiffusionKernel& k, int dx) {
  for (std::size_t i = 0; i < k.tap_count; ++i)
    if (k.taps[i].dy == 0 && k.taps[i].dx == dx) return k.taps[i].weight;
  return 0;
}

template <DiffusionTap T, int C, int Dir>
inline void tap_below(float* const* err, int x, const float* s) noexcept {
  if constexpr (T.dy > 0) {
    constexpr float w = T.weight;
    float* p = err[T.dy] + (x + Dir * T.dx) * C;
    for (int c = 0; c < C; ++c) p[c] += s[c] * w;
  }
}

template <DiffusionKernelId Id, int C, int Dir, std::size_t... I>
inline void taps_below(float* const* err, int x, const float* s,
                       std::index_sequence<I...>) noexcept {
  (tap_below<kKernel<Id>.taps[I], C, Dir>(err, x, s), ...);
}

// The error carried along a row to the next two pixels (taps with dy = 0).
struct Carry {
  float next[3] = {}, after[3] = {};
};

// Pixels [i0, i1) in scan order of row `in` (C values a pixel) with its
// incoming error err[0], which is cleared as it is read; error spread into
// err[1] and err[2]; `scale` = amount / divisor; `carry` comes in from pixel
// i0 − 1 and goes out to pixel i1.
template <DiffusionKernelId Id, int Dir, class Q>
void diffuse_pixels(const Q& q, const float* in, float* const* err, typename Q::Out* out, int w,
                    float scale, int i0, int i1, Carry& carry) noexcept {
  constexpr int C = Q::kChannels;
  constexpr float w1 = current_row_weight(kKernel<Id>, 1), w2 = current_row_weight(kKernel<Id>, 2);
  static_assert(kKernel<Id>.reach_right() <= 2);
  float carry1[C], carry2[C];
  for (int c = 0; c < C; ++c) carry1[c] = carry.next[c], carry2[c] = carry.after[c];
  float* incoming = err[0];
  for (int i = i0; i < i1; ++i) {
    const int x = Dir > 0 ? i : w - 1 - i;
    float v[C], e[C];
    for (int c = 0; c < C; ++c) {
      v[c] = q.clamp(c, in[x * C + c] + incoming[x * C + c] + carry1[c]);
      incoming[x * C + c] = 0.0f;
    }
    q(v, e, out + x * Q::kOut);
    for (int c = 0; c < C; ++c) {
      const float s = e[c] * scale;
      carry1[c] = carry2[c] + s * w1;
      carry2[c] = s * w2;
      e[c] = s;
    }
    taps_below<Id, C, Dir>(err, x, e, std::make_index_sequence<kKernel<Id>.tap_count>{});
  }
  for (int c = 0; c < C; ++c) carry.next[c] = carry1[c], carry.after[c] = carry2[c];
}

template <class Q>
using RowFunction = void (*)(const Q&, const float*, float* const*, typename Q::Out*, int, float,
                             int, int, Carry&) noexcept;

template <class Q, int Dir, std::size_t... K>
constexpr std::array<RowFunction<Q>, sizeof...(K)> row_functions(std::index_sequence<K...>) {
  return {&diffuse_pixels<static_cast<DiffusionKernelId>(K), Dir, Q>...};
}

// One worker's buffers: a row of wanted values, its alpha, its choices.
template <class Q>
struct RowBuffers {
  RowBuffers(const RowSource& source, std::size_t w)
      : wanted(w * Q::kChannels), alpha(source.has_alpha() ? w : 0), out(w * Q::kOut) {}
  std::vector<float> wanted, alpha;
  std::vector<typename Q::Out> out;
  float* alpha_or_null() noexcept { return alpha.empty() ? nullptr : alpha.data(); }
};

template <class Q>
void write_row(RowSink& sink, std::size_t y, RowBuffers<Q>& b) {
  if constexpr (std::is_same_v<typename Q::Out, std::uint8_t>)
    sink.write_indices(y, b.out.data());
  else
    sink.write_levels(y, b.out.data(), b.alpha_or_null());
}

template <class Q>
Result<bool> run_serial(RowSource& source, RowSink& sink, const Q& q, std::size_t k,
                        bool serpentine, float scale) {
  constexpr int C = Q::kChannels;
  constexpr auto kernels = std::make_index_sequence<kDiffusionKernels.size()>{};
  static constexpr auto forward = row_functions<Q, +1>(kernels);
  static constexpr auto backward = row_functions<Q, -1>(kernels);
  const std::size_t w = source.width(), h = source.height();
  const std::size_t margin = kMaxDiffusionReach * C, row_length = w * C + 2 * margin;
  std::vector<float> storage((kMaxDiffusionRows + 1) * row_length, 0.0f);
  std::array<float*, kMaxDiffusionRows + 1> rows{};
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = storage.data() + r * row_length + margin;
  RowBuffers<Q> b(source, w);
  for (std::size_t y = 0; y < h; ++y) {
    Result<bool> ok = source.read(y, b.wanted.data(), b.alpha_or_null());
    if (!ok) return ok;
    const RowFunction<Q> row = serpentine && (y & 1) ? backward[k] : forward[k];
    Carry carry;
    row(q, b.wanted.data(), rows.data(), b.out.data(), static_cast<int>(w), scale, 0,
        static_cast<int>(w), carry);
    write_row(sink, y, b);
    // The current row's error is spent (and cleared): it becomes the
    // farthest row below.
    std::rotate(rows.begin(), rows.begin() + 1, rows.end());
  }
  return true;
}

// Raster-order rows on several workers, each row a block of pixels behind
// the one above. Row y's pixel x needs the error of row y − 1's pixels up to
// x + 2 (the taps below reach two columns either way), and row y − 2's,
// which is further ahead still; and row y's taps into row y + 1 must not
// meet row y − 1's taps into the same row (dy = 2) at the same pixels. So a
// block [x0, x1) of row y waits until row y − 1 has done x1 + 2·reach + 1
// pixels: then every error reaches each pixel from the same taps, in the
// same order, as in one pass, and the sums are the same floats.
//
// Rows are claimed in order from a counter, so a row only ever waits for
// rows claimed earlier by a running worker: any number of workers, and any
// number of them scheduled at once, finishes. A row that fails stops the
// rows below it; the rows above finish, so the error reported is the first
// failing row's, as in one pass.
template <class Q>
class Wavefront {
 public:
  Wavefront(const RowSource& source, const RowSink& sink, const Q& q, RowFunction<Q> row,
            float scale, unsigned workers)
      : source_(source),
        sink_(sink),
        q_(q),
        row_(row),
        scale_(scale),
        workers_(workers),
        w_(source.width()),
        h_(source.height()),
        ring_(workers + kMaxDiffusionRows + 1),
        row_length_(w_ * Q::kChannels + 2 * kMaxDiffusionReach * Q::kChannels),
        storage_(ring_ * row_length_, 0.0f),
        progress_(ring_) {}

  Result<bool> run() {
    run_strips(workers_, workers_, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) work();
    });
    if (failure_) return *failure_;
    return true;
  }

 private:
  static constexpr std::size_t kBlock = 64;
  static constexpr std::size_t kLead = 2 * kMaxDiffusionReach + 1;
  static constexpr std::size_t kNone = ~std::size_t{0};

  float* error_row(std::size_t y) noexcept {
    return storage_.data() + (y % ring_) * row_length_ + kMaxDiffusionReach * Q::kChannels;
  }
  // Row y's progress, y·(w + 1) + pixels done: each slot only grows, so a
  // slot's value from an earlier row never reads as this one's.
  std::uint64_t mark(std::size_t y, std::size_t pixels) const noexcept {
    return static_cast<std::uint64_t>(y) * (w_ + 1) + pixels;
  }
  // Waits until `value` reaches `target`; false when row y is given up
  // (a row above it failed).
  bool wait_for(const std::atomic<std::uint64_t>& value, std::uint64_t target,
                std::size_t y) const {
    for (unsigned spin = 0;; ++spin) {
      if (value.load(std::memory_order_acquire) >= target) return true;
      if (failed_row_.load(std::memory_order_acquire) < y) return false;
      if (spin >= 64) std::this_thread::yield();
    }
  }
  void fail(std::size_t y, Error e) {
    const std::lock_guard lock(failure_mutex_);
    if (y < failed_row_.load(std::memory_order_relaxed)) {
      failed_row_.store(y, std::memory_order_release);
      failure_ = std::move(e);
    }
  }

  void work() {
    RowSource source = source_;
    RowSink sink = sink_;
    RowBuffers<Q> b(source, w_);
    for (;;) {
      const std::size_t y = next_row_.fetch_add(1, std::memory_order_relaxed);
      if (y >= h_ || failed_row_.load(std::memory_order_acquire) < y) return;
      Result<bool> read = source.read(y, b.wanted.data(), b.alpha_or_null());
      if (!read) return fail(y, read.error());
      float* err[] = {error_row(y), error_row(y + 1), error_row(y + 2)};
      Carry carry;
      for (std::size_t x0 = 0; x0 < w_; x0 += kBlock) {
        const std::size_t x1 = std::min(w_, x0 + kBlock);
        if (y > 0 &&
            !wait_for(progress_[(y - 1) % ring_], mark(y - 1, std::min(w_, x1 + kLead)), y))
          return;
        row_(q_, b.wanted.data(), err, b.out.data(), static_cast<int>(w_), scale_,
             static_cast<int>(x0), static_cast<int>(x1), carry);
        progress_[y % ring_].store(mark(y, x1), std::memory_order_release);
      }
      write_row(sink, y, b);
    }
  }

  const RowSource& source_;
  const RowSink& sink_;
  const Q& q_;
  RowFunction<Q> row_;
  float scale_;
  unsigned workers_;
  std::size_t w_, h_, ring_, row_length_;
  std::vector<float> storage_;
  std::vector<std::atomic<std::uint64_t>> progress_;
  std::atomic<std::size_t> next_row_{0};
  std::atomic<std::size_t> failed_row_{kNone};
  std::mutex failure_mutex_;
  std::optional<Error> failure_;
};

template <class Q>
Result<bool> run(RowSource& source, RowSink& sink, const Q& q, DiffusionKernelId id,
                 bool serpentine, float amount, unsigned threads) {
  const std::size_t k = static_cast<std::size_t>(id);
  const float scale = amount / static_cast<float>(diffusion_kernel(id).divisor);
  const std::size_t h = source.height();
  // Serpentine rows need all of the row above; a streamed source or sink
  // holds one row and is used in row order.
  const bool one_pass = serpentine || source.streams() || sink.streams();
  const unsigned workers =
      one_pass ? 1u : static_cast<unsigned>(std::min<std::size_t>(resolve_threads(threads), h));
  if (workers <= 1) return run_serial(source, sink, q, k, serpentine, scale);
  constexpr auto kernels = std::make_index_sequence<kDiffusionKernels.size()>{};
  static constexpr auto forward = row_functions<Q, +1>(kernels);
  return Wavefront<Q>(source, sink, q, forward[k], scale, workers).run();
}

template <int C>
Result<bool> run_levels(RowSource& source, RowSink& sink, const EnginePlan& plan,
                        DiffusionKernelId id, bool serpentine, float amount, unsigned threads) {
  bool two = true;
  for (int c = 0; c < C; ++c) two = two && plan.levels[static_cast<std::size_t>(c)].size() == 2;
  if (two) {
    TwoLevels<C> q{};
    for (int c = 0; c < C; ++c) {
      const LevelSet& s = plan.levels[static_cast<std::size_t>(c)];
      q.mid[c] = s.midpoint(0), q.lo[c] = s.value(0), q.hi[c] = s.value(1);
    }
    return run(source, sink, q, id, serpentine, amount, threads);
  }
  ManyLevels<C> q{};
  for (int c = 0; c < C; ++c) q.set[c] = &plan.levels[static_cast<std::size_t>(c)];
  return run(source, sink, q, id, serpentine, amount, threads);
}

}  // namespace

Result<bool> run_error_diffusion(RowSource& source, RowSink& sink, const EnginePlan& plan,
                                 DiffusionKernelId kernel, bool serpentine, float amount,
                                 unsigned threads) {
  if (plan.palette) {
    const PaletteChoice q{&*plan.palette};
    return run(source, sink, q, kernel, serpentine, amount, threads);
  }
  return plan.channels == 1
             ? run_levels<1>(source, sink, plan, kernel, serpentine, amount, threads)
             : run_levels<3>(source, sink, plan, kernel, serpentine, amount, threads);
}

}  // namespace colourconv::fb::detail
