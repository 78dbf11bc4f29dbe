// A*'s open list: a 4-ary min-heap of (f, g, cell) entries in lexicographic order.
// Source: d-ary heaps (Johnson 1975); the order is total, so pops match any exact priority queue.
#pragma once

#include <cstddef>
#include <vector>

namespace dsloc {

struct OpenEntry {
  double f;  // cost so far + heuristic
  double g;  // cost so far
  int cell;
};

// The entry to pop first: smaller f, then smaller g, then the smaller cell index.
inline bool PopsBefore(const OpenEntry& a, const OpenEntry& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g < b.g;
  return a.cell < b.cell;
}

// Four children per node: half the depth of a binary heap, the children in one cache line.
class OpenList {
 public:
  bool empty() const { return heap_.empty(); }
  const OpenEntry& top() const { return heap_.front(); }

  void push(const OpenEntry& e) {
    std::size_t at = heap_.size();
    heap_.push_back(e);
    while (at > 0) {
      const std::size_t parent = (at - 1) / 4;
      if (!PopsBefore(e, heap_[parent])) break;
      heap_[at] = heap_[parent];
      at = parent;
    }
    heap_[at] = e;
  }

  void pop() {
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    if (heap_.empty()) return;
    const std::size_t n = heap_.size();
    std::size_t at = 0;
    for (;;) {
      const std::size_t first = 4 * at + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + 4 < n ? first + 4 : n;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (PopsBefore(heap_[c], heap_[best])) best = c;
      }
      if (!PopsBefore(heap_[best], last)) break;
      heap_[at] = heap_[best];
      at = best;
    }
    heap_[at] = last;
  }

 private:
  std::vector<OpenEntry> heap_;
};

}  // namespace dsloc
