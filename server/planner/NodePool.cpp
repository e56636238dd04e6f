#include "planner/NodePool.h"

#include <algorithm>

namespace feint::planner {

NodePool::NodePool(std::size_t capacity) : m_capacity(capacity), m_limit(capacity) {
    m_nodes.reserve(capacity);
}

void NodePool::clear() {
    m_free.clear();
    for (std::size_t i = m_nodes.size(); i-- > 0;) {
        m_nodes[i].flags = 0;
        m_free.push_back(static_cast<NodeIndex>(i));
    }
    m_used = 0;
}

void NodePool::prefetchNext(std::size_t count) const {
    const std::size_t from_free = std::min(count, m_free.size());
    for (std::size_t k = 0; k < from_free; ++k) {
        __builtin_prefetch(&m_nodes[static_cast<std::size_t>(m_free[m_free.size() - 1 - k])], 1);
    }
    // The rest from the high-water mark: reserved, contiguous, not yet constructed.
    const TreeNode* next = m_nodes.data() + m_nodes.size();
    for (std::size_t k = from_free; k < count && m_nodes.size() + (k - from_free) < m_capacity;
         ++k) {
        __builtin_prefetch(next + (k - from_free), 1);
    }
}

void NodePool::setLimit(std::size_t limit) {
    m_limit = std::min(limit, m_capacity);
}

NodeIndex NodePool::allocate() {
    if (m_used >= m_limit) {
        return kNoNode;
    }
    NodeIndex i = kNoNode;
    if (m_free.empty()) {
        // Within the reservation: no reallocation, references to other nodes stay valid.
        i = static_cast<NodeIndex>(m_nodes.size());
        m_nodes.emplace_back();
    } else {
        i = m_free.back();
        m_free.pop_back();
    }
    TreeNode& n = (*this)[i];
    const std::uint16_t generation = static_cast<std::uint16_t>(n.generation + 1);
    n = TreeNode{};
    n.generation = generation;
    n.flags = TreeNode::kInUse;
    ++m_used;
    return i;
}

void NodePool::release(NodeIndex index) {
    (*this)[index].flags = 0;
    m_free.push_back(index);
    --m_used;
}

}  // namespace feint::planner
