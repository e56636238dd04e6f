#include "planner/Frontier.h"

namespace feint::planner {

void Frontier::push(const FrontierEntry& entry) {
    std::size_t i = m_heap.size();
    m_heap.push_back(entry);
    while (i > 0) {
        const std::size_t parent = (i - 1) / kArity;
        if (!before(entry, m_heap[parent])) {
            break;
        }
        m_heap[i] = m_heap[parent];
        i = parent;
    }
    m_heap[i] = entry;
}

void Frontier::pop() {
    const FrontierEntry last = m_heap.back();
    m_heap.pop_back();
    if (!m_heap.empty()) {
        m_heap.front() = last;
        siftDown(0);
    }
}

void Frontier::siftDown(std::size_t i) {
    const std::size_t n = m_heap.size();
    const FrontierEntry entry = m_heap[i];
    for (;;) {
        const std::size_t first = i * kArity + 1;
        if (first >= n) {
            break;
        }
        const std::size_t end = first + kArity < n ? first + kArity : n;
        std::size_t best = first;
        for (std::size_t c = first + 1; c < end; ++c) {
            if (before(m_heap[c], m_heap[best])) {
                best = c;
            }
        }
        if (!before(m_heap[best], entry)) {
            break;
        }
        m_heap[i] = m_heap[best];
        i = best;
    }
    m_heap[i] = entry;
}

void Frontier::build() {
    if (m_heap.size() < 2) {
        return;
    }
    for (std::size_t i = (m_heap.size() - 2) / kArity + 1; i-- > 0;) {
        siftDown(i);
    }
}

}  // namespace feint::planner
