// Octree quantisation (Gervautz & Purgathofer 1988) with sibling merges by
// the least added squared error in the matching space: quantise.hpp.
#include <cstdint>
#include <queue>
#include <tuple>

#include "detail/quantisers.hpp"

namespace colourconv::fb::detail {
namespace {

struct Cluster {
  double weight = 0;
  double sum[3] = {0, 0, 0};

  void add(const Cluster& o) noexcept {
    weight += o.weight;
    for (int k = 0; k < 3; ++k) sum[k] += o.sum[k];
  }
};

// The squared error merging a and b adds (Ward): wa·wb/(wa + wb) · |μa − μb|².
double merge_cost(const Cluster& a, const Cluster& b) noexcept {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = a.sum[k] / a.weight - b.sum[k] / b.weight;
    d2 += d * d;
  }
  return a.weight * b.weight / (a.weight + b.weight) * d2;
}

enum class State : std::uint8_t { Pending, Active, Collapsed };

struct Node {
  std::int32_t parent = -1;
  std::int32_t child[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
  int pending = 0;  // children not yet collapsed
  State state = State::Pending;
  std::vector<Cluster> clusters;  // Active: one per collapsed child, merged down
  Cluster own;                    // Collapsed: the node's single cluster
  int version = 0;
};

struct Candidate {
  double cost;
  std::int32_t node;
  int version;
  std::size_t a, b;
  bool operator>(const Candidate& o) const noexcept {
    return std::tie(cost, node) > std::tie(o.cost, o.node);
  }
};

class Octree {
 public:
  explicit Octree(std::span<const WeightedColour> colours) {
    nodes_.emplace_back();  // the root
    for (const WeightedColour& c : colours) insert(c);
  }

  std::vector<Centre> reduce(std::size_t k) {
    std::size_t count = leaves_;
    // Leaves are collapsed from the start; their parents may be ready.
    for (std::int32_t leaf : leaf_ids_) notify_parent(leaf);
    while (count > k && !queue_.empty()) {
      const Candidate c = queue_.top();
      queue_.pop();
      Node& n = nodes_[static_cast<std::size_t>(c.node)];
      if (n.state != State::Active || n.version != c.version) continue;
      n.clusters[c.a].add(n.clusters[c.b]);
      n.clusters.erase(n.clusters.begin() + static_cast<std::ptrdiff_t>(c.b));
      --count;
      settle(c.node);
    }
    std::vector<Centre> centres;
    const auto add = [&](const Cluster& cl) {
      centres.push_back({cl.sum[0] / cl.weight, cl.sum[1] / cl.weight, cl.sum[2] / cl.weight});
    };
    for (const Node& n : nodes_) {
      if (n.state == State::Active)
        for (const Cluster& cl : n.clusters) add(cl);
      if (n.state == State::Collapsed &&
          (n.parent < 0 || nodes_[static_cast<std::size_t>(n.parent)].state == State::Pending))
        add(n.own);
    }
    return centres;
  }

 private:
  void insert(const WeightedColour& c) {
    std::int32_t node = 0;
    for (int depth = 0; depth < 8; ++depth) {
      const int shift = 7 - depth;
      const int index =
          static_cast<int>(((c.packed >> (16 + shift)) & 1) << 2 |
                           ((c.packed >> (8 + shift)) & 1) << 1 | ((c.packed >> shift) & 1));
      std::int32_t next = nodes_[static_cast<std::size_t>(node)].child[index];
      if (next < 0) {
        next = static_cast<std::int32_t>(nodes_.size());
        nodes_[static_cast<std::size_t>(node)].child[index] = next;
        nodes_[static_cast<std::size_t>(node)].pending++;
        nodes_.emplace_back();
        nodes_.back().parent = node;
      }
      node = next;
    }
    Node& leaf = nodes_[static_cast<std::size_t>(node)];
    leaf.state = State::Collapsed;
    leaf.own.weight = c.weight;
    for (int k = 0; k < 3; ++k) leaf.own.sum[k] = c.weight * c.x[k];
    ++leaves_;
    leaf_ids_.push_back(node);
  }

  void notify_parent(std::int32_t node) {
    const std::int32_t p = nodes_[static_cast<std::size_t>(node)].parent;
    if (p < 0) return;
    Node& parent = nodes_[static_cast<std::size_t>(p)];
    if (--parent.pending > 0) return;
    parent.state = State::Active;
    for (std::int32_t ch : parent.child)
      if (ch >= 0) parent.clusters.push_back(nodes_[static_cast<std::size_t>(ch)].own);
    settle(p);
  }

  // An active node: collapse it if one cluster is left, else queue its
  // cheapest pair.
  void settle(std::int32_t id) {
    Node& n = nodes_[static_cast<std::size_t>(id)];
    ++n.version;
    if (n.clusters.size() == 1) {
      n.own = n.clusters[0];
      n.clusters.clear();
      n.state = State::Collapsed;
      notify_parent(id);
      return;
    }
    Candidate best{0, id, n.version, 0, 0};
    bool found = false;
    for (std::size_t a = 0; a < n.clusters.size(); ++a)
      for (std::size_t b = a + 1; b < n.clusters.size(); ++b) {
        const double cost = merge_cost(n.clusters[a], n.clusters[b]);
        if (!found || cost < best.cost) best.cost = cost, best.a = a, best.b = b, found = true;
      }
    queue_.push(best);
  }

  std::vector<Node> nodes_;
  std::size_t leaves_ = 0;
  std::vector<std::int32_t> leaf_ids_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue_;
};

}  // namespace

std::vector<Centre> octree_quantise(std::span<const WeightedColour> colours, std::size_t k) {
  if (colours.empty()) return {};
  Octree tree(colours);
  return tree.reduce(k);
}

}  // namespace colourconv::fb::detail
