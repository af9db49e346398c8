#pragma once
/// @file
/// A set of DMG nodes a gripper must not enter in a query (e.g. contact configurations its arm
/// cannot reach by inverse kinematics), as a bitset over node ids. Built once by the caller for a
/// graph; queries only read it (no allocation on the query path).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <wrench_balancing/core/assert.hpp>

namespace wrench_balancing::planning {

/// Bitset over the node ids of one DMG: a set bit forbids the node.
class NodeMask {
 public:
  NodeMask() = default;
  /// A mask for a graph of `num_nodes` nodes, every node allowed.
  explicit NodeMask(std::size_t num_nodes) { resize(num_nodes); }

  /// Resizes to `num_nodes` nodes and allows every node.
  void resize(std::size_t num_nodes) {
    size_ = num_nodes;
    words_.assign((num_nodes + 63) / 64, 0);
  }
  /// Number of node ids covered (must equal the graph's num_nodes() in a query).
  std::size_t size() const noexcept { return size_; }

  /// Forbids node n. @throws std::invalid_argument when n >= size().
  void forbid(std::uint32_t n) {
    check(n);
    words_[n >> 6] |= std::uint64_t{1} << (n & 63U);
  }
  /// Allows node n again. @throws std::invalid_argument when n >= size().
  void allow(std::uint32_t n) {
    check(n);
    words_[n >> 6] &= ~(std::uint64_t{1} << (n & 63U));
  }
  /// Allows every node.
  void clear() noexcept {
    for (auto& w : words_) w = 0;
  }
  /// True when node n is forbidden (n < size(), unchecked).
  bool forbidden(std::uint32_t n) const noexcept {
    return (words_[n >> 6] >> (n & 63U)) & std::uint64_t{1};
  }
  /// Number of forbidden nodes.
  std::size_t count() const noexcept {
    std::size_t c = 0;
    for (std::uint64_t w : words_) c += static_cast<std::size_t>(__builtin_popcountll(w));
    return c;
  }

 private:
  void check(std::uint32_t n) const {
    if (n >= size_) throw_invalid_argument("NodeMask", "node", n, "must be < the mask's size");
  }
  std::vector<std::uint64_t> words_;
  std::size_t size_ = 0;
};

}  // namespace wrench_balancing::planning
