// Weighted k-means (Lloyd) in the matching space: quantise.hpp.
#include <vector>

#include "detail/quantisers.hpp"

namespace colourconv::fb::detail {
namespace {

Point3 to_point(const Centre& c) {
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

}  // namespace

KMeansResult kmeans(std::span<const WeightedColour> colours, std::vector<Centre> seeds,
                    std::span<const Point3> fixed, int max_iterations) {
  KMeansResult result;
  const std::size_t nf = fixed.size(), k = seeds.size();
  result.centres = std::move(seeds);
  if (colours.empty() || k == 0) return result;
  std::vector<std::uint32_t> assignment(colours.size(), UINT32_MAX);
  std::vector<float> distance(colours.size());
  std::vector<Point3> points(nf + k);
  for (std::size_t j = 0; j < nf; ++j) points[j] = fixed[j];
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    for (std::size_t j = 0; j < k; ++j) points[nf + j] = to_point(result.centres[j]);
    const KdTree tree(points);
    bool changed = false;
    for (std::size_t i = 0; i < colours.size(); ++i) {
      const NearestPoint p = tree.nearest(colours[i].x);
      changed = changed || p.index != assignment[i];
      assignment[i] = p.index, distance[i] = p.distance;
    }
    result.iterations = iteration + 1;
    if (!changed) break;
    // Each movable centre to the weighted mean of its colours.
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
      // An empty centre goes to the colour farthest from its own centre.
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

}  // namespace colourconv::fb::detail
