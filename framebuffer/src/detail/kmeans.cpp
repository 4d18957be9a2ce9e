// Weighted k-means (Lloyd) in the matching space: quantise.hpp.
//
// Each iteration's assignment is the exact nearest centre of every colour
// (KdTree::nearest, ties to the lowest index), but most colours are not
// searched again: Hamerly's bounds (G. Hamerly, "Making k-means even faster",
// SIAM International Conference on Data Mining, 2010) prove that their
// centre has not changed. Each colour keeps an upper bound u on the distance
// to its centre and a lower bound l on the distance to every other; when the
// centres move by δ, u grows by its centre's δ and l shrinks by the largest
// other δ. If u < l, or u < s/2 where s is the distance from its centre to
// the nearest other centre (then every other centre is farther than s − u >
// u), no other centre can be nearer and the search is skipped.
//
// The skip must give what the search would: the search compares squared
// distances computed in float (kd_tree.hpp), so the bounds are on the exact
// distances between the float points, widened by kMargin — far more than the
// few ulp by which a float squared distance can differ from the exact one —
// and a colour is skipped only when u · (1 + kMargin) < l. Then its centre is
// nearer by a relative gap no float rounding can close, and the result is
// that of Lloyd's iteration with a full search of every colour
// (tests/framebuffer/detail/kmeans_test.cpp compares the two).
//
// The assignment runs on oneTBB's workers (colours in fixed blocks); the
// sums that move the centres are taken in colour order on one thread, so the
// result does not depend on the number of threads.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "detail/quantisers.hpp"
#include "detail/strips.hpp"

namespace colourconv::fb::detail {
namespace {

// Relative widening of every bound (a float squared distance is within
// about 4 · 2⁻²⁴ of the exact one; this is 400 times that).
constexpr double kMargin = 1e-5;
// Colours per block of the parallel assignment.
constexpr std::size_t kBlock = 8192;

Point3 to_point(const Centre& c) {
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

double distance(const Point3& a, const Point3& b) noexcept {
  const double d0 = static_cast<double>(a[0]) - b[0], d1 = static_cast<double>(a[1]) - b[1],
               d2 = static_cast<double>(a[2]) - b[2];
  return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

// Bounds from a float squared distance: above and below the exact distance.
double upper(float squared) noexcept {
  return std::sqrt(double{squared}) * (1 + kMargin);
}
double lower(float squared) noexcept {
  return std::sqrt(double{squared}) * (1 - kMargin);
}

bool surely_nearer(double u, double l) noexcept {
  return u * (1 + kMargin) < l;
}

}  // namespace

KMeansResult kmeans(std::span<const WeightedColour> colours, std::vector<Centre> seeds,
                    std::span<const Point3> fixed, int max_iterations, double tolerance,
                    unsigned threads) {
  KMeansResult result;
  const std::size_t nf = fixed.size(), k = seeds.size(), n = colours.size();
  result.centres = std::move(seeds);
  if (colours.empty() || k == 0) return result;
  const std::size_t m = nf + k;
  std::vector<std::uint32_t> assignment(n, UINT32_MAX);
  std::vector<double> up(n), low(n);
  std::vector<Point3> points(m), previous;
  std::vector<double> drift(m, 0.0), half_gap(m, 0.0);
  for (std::size_t j = 0; j < nf; ++j) points[j] = fixed[j];
  double previous_error = INFINITY;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    previous = points;
    for (std::size_t j = 0; j < k; ++j) points[nf + j] = to_point(result.centres[j]);
    const KdTree tree(points);
    // How far each centre moved, and the largest and second-largest moves
    // (a colour's lower bound shrinks by the largest move of another centre).
    std::size_t most = 0;
    for (std::size_t j = 0; j < m; ++j) {
      drift[j] = iteration == 0 ? 0.0 : distance(points[j], previous[j]) * (1 + kMargin);
      if (drift[j] > drift[most]) most = j;
    }
    double second_most = 0;
    for (std::size_t j = 0; j < m; ++j)
      if (j != most) second_most = std::max(second_most, drift[j]);
    // Half the distance from each centre to its nearest other centre.
    for (std::size_t j = 0; j < m; ++j) {
      double gap = INFINITY;
      for (std::size_t i = 0; i < m; ++i)
        if (i != j) gap = std::min(gap, distance(points[i], points[j]));
      half_gap[j] = 0.5 * gap * (1 - kMargin);
    }

    std::atomic<bool> changed{false};
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    run_strips(blocks, threads, [&](std::size_t b0, std::size_t b1) {
      bool block_changed = false;
      for (std::size_t i = b0 * kBlock; i < std::min(n, b1 * kBlock); ++i) {
        const std::uint32_t a = assignment[i];
        if (a != UINT32_MAX) {
          up[i] += drift[a];
          low[i] -= a == most ? second_most : drift[most];
          const double bound = std::max(low[i], half_gap[a]);
          if (surely_nearer(up[i], bound)) continue;
          // Tighten the upper bound to the distance itself and try again.
          up[i] = upper(squared_distance(points[a], colours[i].x));
          if (surely_nearer(up[i], bound)) continue;
        }
        const NearestTwo p = tree.nearest_two(colours[i].x);
        block_changed = block_changed || p.nearest.index != a;
        assignment[i] = p.nearest.index;
        up[i] = upper(p.nearest.distance);
        low[i] = lower(p.second);
      }
      if (block_changed) changed.store(true, std::memory_order_relaxed);
    });
    result.iterations = iteration + 1;
    if (!changed.load()) break;
    // Each movable centre to the weighted mean of its colours.
    // The sums run over every centre, fixed ones too, for the squared error.
    std::vector<double> weight(m, 0.0), sum_squares(m, 0.0);
    std::vector<Centre> sum(m, Centre{0, 0, 0});
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = assignment[i];
      const double w = colours[i].weight;
      weight[j] += w;
      for (int a = 0; a < 3; ++a) {
        const double x = colours[i].x[a];
        sum[j][a] += w * x;
        sum_squares[j] += w * x * x;
      }
    }
    // The weighted squared error of this assignment about the centres it
    // moves them to (Σ w|x − c|² = Σ w|x|² − 2 c·Σ w x + W |c|², c = Σ w x / W
    // for a movable centre).
    double error = 0;
    for (std::size_t j = 0; j < m; ++j) {
      if (weight[j] == 0) continue;
      double cross = 0, centre2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double c = j < nf ? double{points[j][a]} : sum[j][a] / weight[j];
        cross += c * sum[j][a], centre2 += c * c;
      }
      error += sum_squares[j] - 2 * cross + weight[j] * centre2;
    }
    const bool converged =
        tolerance > 0 && iteration > 0 && previous_error - error <= tolerance * previous_error;
    previous_error = error;
    weight.erase(weight.begin(), weight.begin() + static_cast<std::ptrdiff_t>(nf));
    sum.erase(sum.begin(), sum.begin() + static_cast<std::ptrdiff_t>(nf));
    const bool any_empty = std::find(weight.begin(), weight.end(), 0.0) != weight.end();
    // An empty centre goes to the colour farthest from its own centre (the
    // float squared distance the search gives).
    std::vector<float> far_distance;
    std::vector<bool> reseeded;
    if (any_empty) {
      far_distance.resize(n);
      reseeded.assign(n, false);
      for (std::size_t i = 0; i < n; ++i)
        far_distance[i] = squared_distance(points[assignment[i]], colours[i].x);
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (weight[j] > 0) {
        for (int a = 0; a < 3; ++a) result.centres[j][a] = sum[j][a] / weight[j];
        continue;
      }
      std::size_t far = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!reseeded[i] && (far == n || far_distance[i] > far_distance[far])) far = i;
      if (far == n) continue;
      reseeded[far] = true;
      far_distance[far] = 0;
      for (int a = 0; a < 3; ++a) result.centres[j][a] = colours[far].x[a];
    }
    if (converged) break;
  }
  return result;
}

}  // namespace colourconv::fb::detail
