// The weighted rank of a sequence without sorting it: the element at which
// the running weight, in sorted order, first reaches a target (a weighted
// median, a percentile of pixels). Quickselect (C. A. R. Hoare, "Algorithm
// 65: Find", CACM 1961) over std::nth_element: each step places the middle
// element, sums the weight before it and keeps the half that holds the
// target, so the work is linear in the length rather than n log n.
#pragma once

#include <algorithm>
#include <iterator>

namespace colourconv::fb::detail {

// For a non-empty [first, last) and a strict weak order `less`: returns the
// first element, in sorted order, whose running weight (its own included)
// is at least `target` — the last one if the total falls short — and leaves
// the range partitioned around it: every element before it is not greater,
// every element after it not less. The running weights are summed in
// partition order, not sorted order, so a target that the sorted running sum
// meets exactly may, by rounding, be placed one element on.
template <class It, class Less, class Weight>
It weighted_select(It first, It last, double target, Less less, Weight weight) {
  const It end = last;
  double before = 0;  // the weight of everything left of `first`
  while (last - first > 1) {
    const It mid = first + (last - first) / 2;
    std::nth_element(first, mid, last, less);
    double left = 0;
    for (It i = first; i != mid; ++i) left += weight(*i);
    if (before + left >= target) {
      last = mid;  // reached before mid
      continue;
    }
    before += left;
    if (before + weight(*mid) >= target) return mid;
    before += weight(*mid);
    first = std::next(mid);
  }
  return first == end ? std::prev(end) : first;
}

}  // namespace colourconv::fb::detail
