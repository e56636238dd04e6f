#include "planner/NodePool.h"

namespace feint::planner {

NodePool::NodePool(std::size_t capacity) : m_nodes(capacity) {
    clear();
}

void NodePool::clear() {
    m_free = kNoNode;
    for (std::size_t i = m_nodes.size(); i-- > 0;) {
        TreeNode& n = m_nodes[i];
        n.flags = 0;
        n.next_sibling = m_free;
        m_free = static_cast<NodeIndex>(i);
    }
    m_used = 0;
}

NodeIndex NodePool::allocate() {
    if (m_free == kNoNode) {
        return kNoNode;
    }
    const NodeIndex i = m_free;
    TreeNode& n = (*this)[i];
    m_free = n.next_sibling;
    const std::uint16_t generation = static_cast<std::uint16_t>(n.generation + 1);
    n = TreeNode{};
    n.generation = generation;
    n.flags = TreeNode::kInUse;
    ++m_used;
    return i;
}

void NodePool::release(NodeIndex index) {
    TreeNode& n = (*this)[index];
    n.flags = 0;
    n.next_sibling = m_free;
    m_free = index;
    --m_used;
}

}  // namespace feint::planner
