#pragma once

#include <cstddef>
#include <functional>

namespace feint::world {

/// Runs body(i) for every i in [0, count), on any threads, returning when all are done (a
/// worker pool's run). Empty: the caller runs the loop itself, on its own thread.
using ParallelFor =
    std::function<void(std::size_t count, const std::function<void(std::size_t)>& body)>;

/// Runs the loop through `each`, or on the calling thread when it is empty.
inline void forEachIndex(const ParallelFor& each, std::size_t count,
                         const std::function<void(std::size_t)>& body) {
    if (each) {
        each(count, body);
        return;
    }
    for (std::size_t i = 0; i < count; ++i) {
        body(i);
    }
}

}  // namespace feint::world
