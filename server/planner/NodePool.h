#pragma once

#include "planner/TreeNode.h"

#include <cstddef>
#include <vector>

namespace feint::planner {

/// A fixed-capacity pool of tree nodes with a free list. Capacity is set at construction and
/// never grows: a full pool is reported (allocate returns kNoNode), never a crash.
class NodePool {
  public:
    explicit NodePool(std::size_t capacity);

    /// A fresh node (all fields default, generation bumped), or kNoNode when the pool is full.
    NodeIndex allocate();
    /// Returns a node to the free list.
    void release(NodeIndex index);
    /// Frees every node.
    void clear();

    TreeNode& operator[](NodeIndex i) { return m_nodes[static_cast<std::size_t>(i)]; }
    const TreeNode& operator[](NodeIndex i) const { return m_nodes[static_cast<std::size_t>(i)]; }

    std::size_t capacity() const { return m_nodes.size(); }
    std::size_t used() const { return m_used; }
    std::size_t available() const { return m_nodes.size() - m_used; }

  private:
    std::vector<TreeNode> m_nodes;
    NodeIndex m_free = kNoNode;
    std::size_t m_used = 0;
};

}  // namespace feint::planner
