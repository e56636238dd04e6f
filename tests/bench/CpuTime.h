#pragma once

#include <time.h>

namespace feint::bench {

/// CPU seconds this thread has run: unlike the wall clock, it does not count the time other
/// processes on a shared machine take from us, so per-core throughput stays comparable.
inline double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace feint::bench
