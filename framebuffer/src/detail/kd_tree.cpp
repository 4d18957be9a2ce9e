#include "detail/kd_tree.hpp"

#include <algorithm>
#include <numeric>

namespace colourconv::fb::detail {
namespace {
constexpr std::uint32_t kLeafSize = 6;
constexpr int kMaxDepth = 24;  // 2^24 points would need more; palettes hold 256
}  // namespace

NearestPoint brute_force_nearest(std::span<const Point3> points, const Point3& q) noexcept {
  NearestPoint best;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float d = squared_distance(points[i], q);
    if (d < best.distance) best = {static_cast<std::uint32_t>(i), d};
  }
  return best;
}

KdTree::KdTree(std::span<const Point3> points) {
  if (points.empty()) return;
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  nodes_.reserve(2 * points.size() / kLeafSize + 2);
  build(order, 0, static_cast<std::uint32_t>(points.size()), points, 0);
  points_.reserve(points.size());
  for (std::uint32_t i : order) points_.push_back(points[i]);
  index_ = std::move(order);
}

std::uint32_t KdTree::build(std::vector<std::uint32_t>& order, std::uint32_t begin,
                            std::uint32_t end, std::span<const Point3> points, int depth) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  if (end - begin <= kLeafSize || depth >= kMaxDepth) {
    nodes_[id].begin = begin, nodes_[id].end = end;
    return id;
  }
  // Split the widest axis at the median point.
  Point3 lo = points[order[begin]], hi = lo;
  for (std::uint32_t i = begin; i < end; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], points[order[i]][k]);
      hi[k] = std::max(hi[k], points[order[i]][k]);
    }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     return points[a][axis] < points[b][axis] ||
                            (points[a][axis] == points[b][axis] && a < b);
                   });
  // Points before mid are ≤ the split, points from mid on are ≥ it.
  const float split = points[order[mid]][axis];
  const std::uint32_t left = build(order, begin, mid, points, depth + 1);
  const std::uint32_t right = build(order, mid, end, points, depth + 1);
  Node& n = nodes_[id];
  n.leaf = false, n.axis = static_cast<std::uint8_t>(axis), n.split = split;
  n.left = left, n.right = right;
  return id;
}

// The depth-first search both queries share: `best.bound()` is the distance
// beyond which a point cannot change the answer, `best.offer(index, d)`
// takes a point's distance.
template <class Best>
void KdTree::search(const Point3& q, Best& best) const noexcept {
  if (nodes_.empty()) return;
  struct Item {
    std::uint32_t node;
    float bound;
  };
  Item stack[2 * kMaxDepth + 2];
  int top = 0;
  stack[top++] = {0, 0.0f};
  while (top > 0) {
    const Item item = stack[--top];
    if (item.bound > best.bound()) continue;
    const Node& n = nodes_[item.node];
    if (n.leaf) {
      for (std::uint32_t i = n.begin; i < n.end; ++i)
        best.offer(index_[i], squared_distance(points_[i], q));
      continue;
    }
    const float diff = q[n.axis] - n.split;
    const float plane = diff * diff;
    const std::uint32_t near = diff < 0 ? n.left : n.right, far = diff < 0 ? n.right : n.left;
    // The far side is at least `plane` away; the near side inherits the bound.
    stack[top++] = {far, std::max(item.bound, plane)};
    stack[top++] = {near, item.bound};
  }
}

NearestPoint KdTree::nearest(const Point3& q) const noexcept {
  struct Best {
    NearestPoint p;
    float bound() const noexcept { return p.distance; }
    void offer(std::uint32_t index, float d) noexcept {
      if (d < p.distance || (d == p.distance && index < p.index)) p = {index, d};
    }
  } best;
  search(q, best);
  return best.p;
}

NearestTwo KdTree::nearest_two(const Point3& q) const noexcept {
  struct Best {
    NearestTwo two;
    float bound() const noexcept { return two.second; }
    void offer(std::uint32_t index, float d) noexcept {
      NearestPoint& first = two.nearest;
      if (d < first.distance || (d == first.distance && index < first.index)) {
        // The displaced best becomes the runner-up (+Inf before any point).
        two.second = first.distance;
        first = {index, d};
      } else if (d < two.second) {
        two.second = d;
      }
    }
  } best;
  search(q, best);
  return best.two;
}

}  // namespace colourconv::fb::detail
