// The searches behind the quantisers against their definitions written as
// plain loops: the k-d tree's two-nearest query against every point, the
// weighted selection against a sort, and k-means with Hamerly's bounds
// against Lloyd's iteration with a full search of every colour — bit for
// bit, since the bounds may only skip searches whose answer they prove.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "detail/kd_tree.hpp"
#include "detail/quantisers.hpp"
#include "detail/weighted_select.hpp"

namespace colourconv::fb::detail {
namespace {

std::vector<Point3> random_points(std::size_t n, std::uint32_t seed, float scale = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-scale, scale);
  std::vector<Point3> p(n);
  for (Point3& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

TEST(KdTree, TwoNearestIsTheNearestAndTheLeastDistanceOfTheOthers) {
  for (std::size_t n : {1u, 2u, 7u, 64u, 256u}) {
    std::vector<Point3> points = random_points(n, 11 + static_cast<std::uint32_t>(n));
    if (n >= 7) points[3] = points[5];  // a tie: the lower index wins, the other is second
    const KdTree tree(points);
    for (const Point3& q : random_points(2000, 5)) {
      const NearestTwo got = tree.nearest_two(q);
      const NearestPoint want = brute_force_nearest(points, q);
      ASSERT_EQ(got.nearest.index, want.index) << n;
      ASSERT_EQ(got.nearest.distance, want.distance) << n;
      float second = INFINITY;
      for (std::size_t i = 0; i < n; ++i)
        if (i != want.index) second = std::min(second, squared_distance(points[i], q));
      ASSERT_EQ(std::bit_cast<std::uint32_t>(got.second), std::bit_cast<std::uint32_t>(second))
          << n;
    }
    if (n >= 7) {
      const NearestTwo at_tie = tree.nearest_two(points[5]);
      EXPECT_EQ(at_tie.nearest.index, 3u);
      EXPECT_EQ(at_tie.second, 0.0f);
    }
  }
}

struct Item {
  double key, weight;
};

TEST(WeightedSelect, IsTheFirstElementWhoseRunningWeightReachesTheTarget) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + rng() % 200;
    std::vector<Item> items(n);
    for (Item& it : items)
      it = {static_cast<double>(rng() % 50), static_cast<double>(1 + rng() % 9)};  // ties
    const double total = std::accumulate(items.begin(), items.end(), 0.0,
                                         [](double s, const Item& it) { return s + it.weight; });
    // Integer weights: every running sum is exact, so sorted order decides.
    const double target = std::floor(total * (rng() % 101) / 100.0);
    std::vector<Item> sorted = items;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const Item& a, const Item& b) { return a.key < b.key; });
    double running = 0;
    double want = sorted.back().key;
    for (const Item& it : sorted)
      if ((running += it.weight) >= target) {
        want = it.key;
        break;
      }
    const auto less = [](const Item& a, const Item& b) { return a.key < b.key; };
    const auto at = weighted_select(items.begin(), items.end(), target, less,
                                    [](const Item& it) { return it.weight; });
    ASSERT_EQ(at->key, want) << trial;
    // Partitioned around it, and the weight before it falls short of the target.
    double before = 0;
    for (auto i = items.begin(); i != at; ++i) {
      ASSERT_LE(i->key, at->key);
      before += i->weight;
    }
    for (auto i = at + 1; i != items.end(); ++i) ASSERT_GE(i->key, at->key);
    ASSERT_TRUE(before < target || at == items.begin()) << trial;
  }
}

// Lloyd's iteration as quantise.hpp defines it: every colour searched, the
// first centre of least float squared distance; the sums and the rule for
// an empty centre as in kmeans().
KMeansResult lloyd(std::span<const WeightedColour> colours, std::vector<Centre> centres,
                   std::span<const Point3> fixed, int max_iterations) {
  KMeansResult result;
  const std::size_t nf = fixed.size(), k = centres.size();
  result.centres = std::move(centres);
  std::vector<std::uint32_t> assignment(colours.size(), UINT32_MAX);
  std::vector<float> distance(colours.size());
  std::vector<Point3> points(nf + k);
  std::copy(fixed.begin(), fixed.end(), points.begin());
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    for (std::size_t j = 0; j < k; ++j)
      for (int a = 0; a < 3; ++a) points[nf + j][a] = static_cast<float>(result.centres[j][a]);
    bool changed = false;
    for (std::size_t i = 0; i < colours.size(); ++i) {
      const NearestPoint p = brute_force_nearest(points, colours[i].x);
      changed = changed || p.index != assignment[i];
      assignment[i] = p.index, distance[i] = p.distance;
    }
    result.iterations = iteration + 1;
    if (!changed) break;
    std::vector<double> weight(k, 0.0);
    std::vector<Centre> sum(k, Centre{0, 0, 0});
    for (std::size_t i = 0; i < colours.size(); ++i) {
      if (assignment[i] < nf) continue;
      const std::size_t j = assignment[i] - nf;
      weight[j] += colours[i].weight;
      for (int a = 0; a < 3; ++a) sum[j][a] += colours[i].weight * colours[i].x[a];
    }
    std::vector<bool> reseeded(colours.size(), false);
    for (std::size_t j = 0; j < k; ++j) {
      if (weight[j] > 0) {
        for (int a = 0; a < 3; ++a) result.centres[j][a] = sum[j][a] / weight[j];
        continue;
      }
      std::size_t far = colours.size();
      for (std::size_t i = 0; i < colours.size(); ++i)
        if (!reseeded[i] && (far == colours.size() || distance[i] > distance[far])) far = i;
      if (far == colours.size()) continue;
      reseeded[far] = true;
      distance[far] = 0;
      for (int a = 0; a < 3; ++a) result.centres[j][a] = colours[far].x[a];
    }
  }
  return result;
}

// Colours in clusters (as an image's are) with integer pixel counts.
std::vector<WeightedColour> clustered_colours(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> spread(0.0f, 0.04f);
  const std::vector<Point3> middles = random_points(12, seed + 1, 0.5f);
  std::vector<WeightedColour> c(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point3& m = middles[rng() % middles.size()];
    c[i].x = {m[0] + spread(rng), m[1] + spread(rng), m[2] + spread(rng)};
    c[i].packed = static_cast<std::uint32_t>(i);
    c[i].weight = static_cast<double>(1 + rng() % 20);
  }
  return c;
}

TEST(KMeans, HamerlysBoundsGiveLloydsIterationBitForBit) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const std::vector<WeightedColour> colours = clustered_colours(20000, seed);
    for (std::size_t k : {1u, 16u, 64u, 256u}) {
      const std::vector<Centre> seeds = median_cut(colours, k);
      std::vector<Point3> fixed;
      if (seed == 2) fixed = {colours[0].x, colours[17].x};
      const KMeansResult want = lloyd(colours, seeds, fixed, 30);
      for (unsigned threads : {1u, 3u}) {
        const KMeansResult got = kmeans(colours, seeds, fixed, 30, 0.0, threads);
        ASSERT_EQ(got.iterations, want.iterations) << seed << " " << k << " " << threads;
        ASSERT_EQ(got.centres.size(), want.centres.size());
        for (std::size_t j = 0; j < k; ++j)
          for (int a = 0; a < 3; ++a)
            ASSERT_EQ(std::bit_cast<std::uint64_t>(got.centres[j][a]),
                      std::bit_cast<std::uint64_t>(want.centres[j][a]))
                << "seed " << seed << ", k " << k << ", threads " << threads << ", centre " << j;
      }
    }
  }
}

// Stopping when the squared error falls by less than a fraction only ends
// Lloyd's iteration early: the centres are those of that many iterations.
TEST(KMeans, TheImprovementRuleStopsLloydsIterationEarly) {
  const std::vector<WeightedColour> colours = clustered_colours(20000, 4);
  const std::vector<Centre> seeds = median_cut(colours, 64);
  const KMeansResult all = kmeans(colours, seeds, {}, 40, 0.0, 2);
  const KMeansResult early = kmeans(colours, seeds, {}, 40, 1e-3, 2);
  EXPECT_LT(early.iterations, all.iterations);
  const KMeansResult want = lloyd(colours, seeds, {}, early.iterations);
  for (std::size_t j = 0; j < seeds.size(); ++j)
    for (int a = 0; a < 3; ++a) ASSERT_EQ(early.centres[j][a], want.centres[j][a]) << j;
}

TEST(KMeans, EmptyCentresAreReseededAsLloydsIterationDoes) {
  const std::vector<WeightedColour> colours = clustered_colours(5000, 9);
  // Seeds far from every colour, and three at one point: all but one start
  // empty and are moved to the farthest colours.
  std::vector<Centre> seeds(8, Centre{5, 5, 5});
  seeds[0] = {0, 0, 0};
  const KMeansResult want = lloyd(colours, seeds, {}, 20);
  const KMeansResult got = kmeans(colours, seeds, {}, 20, 0.0, 2);
  ASSERT_EQ(got.iterations, want.iterations);
  for (std::size_t j = 0; j < seeds.size(); ++j)
    for (int a = 0; a < 3; ++a) ASSERT_EQ(got.centres[j][a], want.centres[j][a]) << j;
  EXPECT_GT(want.iterations, 1);
}

}  // namespace
}  // namespace colourconv::fb::detail
