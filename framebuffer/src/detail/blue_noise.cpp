// blue_noise_mask: Ulichney's void-and-cluster method (threshold_mask.hpp).
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "colourconv/fb/threshold_mask.hpp"

namespace colourconv::fb {
namespace {

// S. Vigna's splitmix64 (prng.di.unimi.it/splitmix64.c): a fixed generator,
// so the mask for a seed is the same with every standard library.
std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

constexpr double kSigma = 1.5;  // Ulichney 1993's filter width, in pixels
constexpr int kRadius = 9;      // beyond it the Gaussian is below 2.3e-10

// The ones of a binary pattern on the torus and their energy: each one
// spreads the Gaussian kernel round itself, so a pixel's energy is high in
// a cluster of ones and low in a void.
//
// Each row keeps its tightest cluster and largest void, recomputed only for
// the rows a change reaches (the kernel's 2·kRadius + 1 rows at most), so a
// search scans one entry a row rather than every pixel: for a 256² mask a
// step costs about 10 000 reads rather than 65 536, and the mask comes out
// the same, ties and all (the first in row order wins either way).
class EnergyField {
 public:
  explicit EnergyField(int size)
      : size_(size),
        energy_(cells(size), 0.0),
        ones_(cells(size), 0),
        row_cluster_(static_cast<std::size_t>(size), kNone),
        row_void_(static_cast<std::size_t>(size), kNone),
        stale_(static_cast<std::size_t>(size), 1) {
    // The distinct torus offsets within the cut, each once even when the
    // torus is smaller than the kernel, with their 1-D weights: the 2-D
    // kernel exp(−(dx² + dy²)/2σ²) is the product of two.
    for (int d = 0; d < size; ++d) {
      const int wrapped = d <= size - d ? d : size - d;
      if (wrapped <= kRadius) {
        offsets_.push_back(d);
        weights_.push_back(
            std::exp(-static_cast<double>(wrapped) * wrapped / (2 * kSigma * kSigma)));
      }
    }
  }

  static std::size_t cells(int size) {
    return static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
  }

  void set(std::size_t i, bool one) {
    ones_[i] = one ? 1 : 0;
    const double sign = one ? 1.0 : -1.0;
    const int px = static_cast<int>(i % size_), py = static_cast<int>(i / size_);
    for (std::size_t a = 0; a < offsets_.size(); ++a) {
      int y = py + offsets_[a];
      if (y >= size_) y -= size_;
      stale_[static_cast<std::size_t>(y)] = 1;
      double* row = energy_.data() + static_cast<std::size_t>(y) * size_;
      const double wy = sign * weights_[a];
      for (std::size_t b = 0; b < offsets_.size(); ++b) {
        int x = px + offsets_[b];
        if (x >= size_) x -= size_;
        row[x] += wy * weights_[b];
      }
    }
  }

  bool one(std::size_t i) const { return ones_[i] != 0; }

  // The one of highest energy (the tightest cluster), or the zero of lowest
  // (the largest void); the first in row order on a tie.
  std::size_t tightest_cluster() {
    refresh();
    std::size_t best = 0;
    double value = -std::numeric_limits<double>::infinity();
    for (const std::size_t i : row_cluster_)
      if (i != kNone && energy_[i] > value) {
        value = energy_[i];
        best = i;
      }
    return best;
  }
  std::size_t largest_void() {
    refresh();
    std::size_t best = 0;
    double value = std::numeric_limits<double>::infinity();
    for (const std::size_t i : row_void_)
      if (i != kNone && energy_[i] < value) {
        value = energy_[i];
        best = i;
      }
    return best;
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  // Each changed row's extremes again, by the same scan and the same
  // strict comparisons as the whole-field search: the first in the row wins
  // a tie, and rows are searched in order, so the first in row order does.
  void refresh() {
    const auto n = static_cast<std::size_t>(size_);
    for (std::size_t y = 0; y < n; ++y) {
      if (!stale_[y]) continue;
      stale_[y] = 0;
      std::size_t cluster = kNone, hole = kNone;
      double high = -std::numeric_limits<double>::infinity();
      double low = std::numeric_limits<double>::infinity();
      for (std::size_t i = y * n; i < (y + 1) * n; ++i) {
        if (ones_[i]) {
          if (energy_[i] > high) high = energy_[i], cluster = i;
        } else if (energy_[i] < low) {
          low = energy_[i], hole = i;
        }
      }
      row_cluster_[y] = cluster;
      row_void_[y] = hole;
    }
  }

  int size_;
  std::vector<double> energy_;
  std::vector<unsigned char> ones_;
  std::vector<std::size_t> row_cluster_, row_void_;  // per row, kNone where it has none
  std::vector<unsigned char> stale_;                 // rows whose extremes are out of date
  std::vector<int> offsets_;
  std::vector<double> weights_;
};

}  // namespace

Result<ThresholdMask> blue_noise_mask(int size, std::uint64_t seed) {
  if (size < 4 || size > 256)
    return Error{"blue noise mask: size " + std::to_string(size) +
                 " is not supported (expected 4 to 256)"};
  const std::size_t count = EnergyField::cells(size);

  // The initial binary pattern: a tenth of the pixels, at seeded random
  // places (Ulichney starts from any pattern with fewer ones than zeros).
  EnergyField field(size);
  std::size_t ones = count / 10;
  if (ones == 0) ones = 1;
  std::uint64_t state = seed;
  for (std::size_t placed = 0; placed < ones;) {
    // The top 32 bits times count ≤ 2¹⁶ stay below 2⁶⁴: a uniform index
    // with a bias below 2⁻¹⁶.
    const std::size_t i = static_cast<std::size_t>((splitmix64(state) >> 32) * count >> 32);
    if (!field.one(i)) {
      field.set(i, true);
      ++placed;
    }
  }

  // Relax it: move the one from the tightest cluster into the largest void
  // until the largest void is where that one came from. Ulichney's method
  // converges; the cap only guards the loop.
  for (std::size_t step = 0; step < 4 * count; ++step) {
    const std::size_t cluster = field.tightest_cluster();
    field.set(cluster, false);
    const std::size_t hole = field.largest_void();
    field.set(hole, true);
    if (hole == cluster) break;
  }

  std::vector<std::uint32_t> rank(count);
  // Phase 1: from the relaxed pattern, take ones out of the tightest
  // clusters; each gets the rank of the ones still left.
  EnergyField phase1 = field;
  for (std::size_t left = ones; left > 0; --left) {
    const std::size_t cluster = phase1.tightest_cluster();
    phase1.set(cluster, false);
    rank[cluster] = static_cast<std::uint32_t>(left - 1);
  }
  // Phases 2 and 3: from the relaxed pattern again, put ones into the
  // largest voids up to all N (phase 3's tightest cluster of zeros is the
  // same pixel as phase 2's largest void: see the header).
  for (std::size_t filled = ones; filled < count; ++filled) {
    const std::size_t hole = field.largest_void();
    field.set(hole, true);
    rank[hole] = static_cast<std::uint32_t>(filled);
  }
  return ThresholdMask{size, size, std::move(rank)};
}

}  // namespace colourconv::fb
