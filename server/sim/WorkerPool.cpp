#include "sim/WorkerPool.h"

#include <algorithm>

namespace feint::sim {

WorkerPool::WorkerPool(std::size_t threads) {
    m_threads.reserve(threads);
    for (std::size_t i = 0; i < threads; ++i) {
        m_threads.emplace_back([this] { workerLoop(); });
    }
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_threads) {
        t.join();
    }
}

std::size_t WorkerPool::defaultThreads() {
    const unsigned hw = std::thread::hardware_concurrency();
    return hw > 1 ? hw - 1 : 0;
}

void WorkerPool::drain() {
    // Takes indices a run of them at a time until none is left; called with the mutex
    // unlocked. Runs of about an eighth of a thread's share keep the threads even at the end
    // and the mutex out of the way (a crowd's tick hands out thousands of small items).
    for (;;) {
        std::size_t first = 0;
        std::size_t last = 0;
        const std::function<void(std::size_t)>* body = nullptr;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            if (m_body == nullptr || m_next >= m_count) {
                return;
            }
            const std::size_t run =
                std::max<std::size_t>(1, m_count / (8 * (m_threads.size() + 1)));
            first = m_next;
            last = std::min(m_count, first + run);
            m_next = last;
            body = m_body;
        }
        for (std::size_t i = first; i < last; ++i) {
            (*body)(i);
        }
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_finished += last - first;
            if (m_finished == m_count) {
                m_done.notify_all();
            }
        }
    }
}

void WorkerPool::workerLoop() {
    std::size_t seen = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
            if (m_stop) {
                return;
            }
            seen = m_generation;
        }
        drain();
    }
}

void WorkerPool::run(std::size_t count, const std::function<void(std::size_t)>& body) {
    if (count == 0) {
        return;
    }
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_body = &body;
        m_count = count;
        m_next = 0;
        m_finished = 0;
        ++m_generation;
    }
    m_wake.notify_all();
    drain();
    std::unique_lock<std::mutex> lock(m_mutex);
    m_done.wait(lock, [&] { return m_finished == m_count; });
    m_body = nullptr;
}

}  // namespace feint::sim
