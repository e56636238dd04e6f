#pragma once

#include "planner/TreeNode.h"

#include <cstddef>
#include <vector>

namespace feint::planner {

/// A pool of tree nodes with a free list, bounded twice: a capacity set at construction, which
/// never grows (its address space is reserved up front, so a node's reference stays valid
/// while others are allocated), and a limit at or under it that the owner may move at any time
/// (a tree's capacity follows the budget its avatar receives). A full pool is reported
/// (allocate returns kNoNode), never a crash.
///
/// Slots are touched only when first handed out (a high-water mark; the free list serves
/// before it), so memory follows the nodes ever in use at once, not the capacity. The free list
/// is a stack of indices apart from the nodes: taking a slot reads no cold node (a linked list
/// through the nodes made every allocation wait on a cache miss), and the order slots are
/// handed out in is the same (last freed, first reused; after clear, lowest index first).
class NodePool {
  public:
    explicit NodePool(std::size_t capacity);

    /// A fresh node (all fields default, generation bumped), or kNoNode when the pool is full.
    NodeIndex allocate();
    /// Asks the memory system for the slots the next `count` allocations will hand out, so that
    /// their cache misses overlap instead of coming one after another.
    void prefetchNext(std::size_t count) const;
    /// Returns a node to the free list.
    void release(NodeIndex index);
    /// Frees every node.
    void clear();
    /// At most this many nodes in use at once, from now on (clamped to the capacity; nodes
    /// already in use beyond it stay until released).
    void setLimit(std::size_t limit);

    TreeNode& operator[](NodeIndex i) { return m_nodes[static_cast<std::size_t>(i)]; }
    const TreeNode& operator[](NodeIndex i) const { return m_nodes[static_cast<std::size_t>(i)]; }

    std::size_t capacity() const { return m_capacity; }
    std::size_t limit() const { return m_limit; }
    /// Slots ever handed out: indices below it are valid, the rest untouched.
    std::size_t highWater() const { return m_nodes.size(); }
    std::size_t used() const { return m_used; }
    std::size_t available() const { return m_used < m_limit ? m_limit - m_used : 0; }

  private:
    std::vector<TreeNode> m_nodes;  // reserved to m_capacity, grown up to it, never beyond
    std::size_t m_capacity;
    std::size_t m_limit;
    std::vector<NodeIndex> m_free;  // free slots below the high-water mark; the last leaves first
    std::size_t m_used = 0;
};

}  // namespace feint::planner
