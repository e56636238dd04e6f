#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace feint::sim {

/// A fixed set of threads that run one parallel loop at a time: `run(n, body)` calls body(i)
/// for every i in [0, n), spread over the workers and the calling thread, and returns when all
/// are done. Used by the plan phase, where every avatar's tree grows independently.
class WorkerPool {
  public:
    /// `threads` extra threads besides the caller (0: the caller does everything).
    explicit WorkerPool(std::size_t threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    /// Runs body(i) for i in [0, count); body must not throw.
    void run(std::size_t count, const std::function<void(std::size_t)>& body);

    std::size_t threads() const { return m_threads.size(); }

    /// Threads to use on this machine for a pool: hardware threads minus one (the tick's own).
    static std::size_t defaultThreads();

  private:
    void workerLoop();
    void drain();

    std::vector<std::thread> m_threads;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    const std::function<void(std::size_t)>* m_body = nullptr;
    std::size_t m_count = 0;
    std::size_t m_next = 0;
    std::size_t m_finished = 0;
    std::size_t m_generation = 0;
    bool m_stop = false;
};

}  // namespace feint::sim
