#pragma once

#include "planner/TreeNode.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace feint::planner {

/// A frontier node waiting for expansion, as the heap holds it: its priority when pushed, the
/// push order (ties go to the oldest) and the slot's generation (a reused slot makes the entry
/// stale).
struct FrontierEntry {
    float priority;
    std::uint32_t sequence;
    NodeIndex index;
    std::uint16_t generation;
};

/// The frontier of a tree: a max-heap by priority, then by lower sequence, with four children
/// per level (half the levels of a binary heap: a pop touches about half as many cache lines).
/// Keys are unique (the sequence), so the order entries leave in is the same whatever the heap's
/// shape.
class Frontier {
  public:
    bool empty() const { return m_heap.empty(); }
    std::size_t size() const { return m_heap.size(); }
    void clear() { m_heap.clear(); }
    /// The entry that leaves next.
    const FrontierEntry& top() const { return m_heap.front(); }
    void push(const FrontierEntry& entry);
    void pop();
    /// Adds an entry without ordering; build() must follow before top() or pop().
    void append(const FrontierEntry& entry) { m_heap.push_back(entry); }
    /// Orders the entries appended since the last build (all of them: linear time).
    void build();

    /// True when a leaves before b.
    static bool before(const FrontierEntry& a, const FrontierEntry& b) {
        return a.priority > b.priority || (a.priority == b.priority && a.sequence < b.sequence);
    }

  private:
    static constexpr std::size_t kArity = 4;
    void siftDown(std::size_t i);

    std::vector<FrontierEntry> m_heap;
};

}  // namespace feint::planner
