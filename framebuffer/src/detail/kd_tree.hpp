// An exact nearest-neighbour search over a few hundred points in 3-D (a
// palette or the k-means centres in a matching space).
//
// Exact means equal to the brute-force loop below, bit for bit: both compute
// the squared distance with squared_distance() (the same float operations in
// the same order), the nearest point is the one of least distance, ties go to
// the lowest index, and a point whose distance is NaN is never chosen (if no
// distance is less than +Inf, index 0 is returned, as the loop does).
//
// Why the pruning cannot change the answer: a subtree is skipped only when
// the squared distance from the query to its splitting plane, computed in
// float, is strictly greater than the best distance so far. Every point
// beyond the plane is at least as far along that axis, float subtraction and
// multiplication are monotonic, and adding non-negative terms never makes a
// float sum smaller, so each such point's computed distance is at least the
// plane's: it could neither win nor tie.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace colourconv::fb::detail {

using Point3 = std::array<float, 3>;

inline float squared_distance(const Point3& e, const Point3& q) noexcept {
  const float d0 = e[0] - q[0], d1 = e[1] - q[1], d2 = e[2] - q[2];
  return d0 * d0 + d1 * d1 + d2 * d2;
}

struct NearestPoint {
  std::uint32_t index = 0;
  float distance = std::numeric_limits<float>::infinity();  // squared
};

// The nearest point and the distance of the runner-up: the least distance
// among the other points (+Inf when there is one point). k-means keeps the
// runner-up as a lower bound for the points it need not search again.
struct NearestTwo {
  NearestPoint nearest;
  float second = std::numeric_limits<float>::infinity();  // squared
};

// The reference: every point, in index order, the first of least distance.
NearestPoint brute_force_nearest(std::span<const Point3> points, const Point3& q) noexcept;

class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(std::span<const Point3> points);

  // Equal to brute_force_nearest over the points given to the constructor.
  NearestPoint nearest(const Point3& q) const noexcept;
  // `nearest` equal to nearest(q); `second` the least distance of the other
  // points, exactly (a subtree is skipped only when its bound exceeds the
  // runner-up's distance so far, which is at least the best's).
  NearestTwo nearest_two(const Point3& q) const noexcept;
  std::size_t size() const noexcept { return points_.size(); }

 private:
  struct Node {
    float split = 0;
    std::uint8_t axis = 0;
    bool leaf = true;
    std::uint32_t begin = 0, end = 0;  // leaf: points_[begin, end)
    std::uint32_t left = 0, right = 0;
  };
  template <class Best>
  void search(const Point3& q, Best& best) const noexcept;
  std::uint32_t build(std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                      std::span<const Point3> points, int depth);

  std::vector<Node> nodes_;
  std::vector<Point3> points_;        // in leaf order
  std::vector<std::uint32_t> index_;  // original index of points_[i]
};

}  // namespace colourconv::fb::detail
