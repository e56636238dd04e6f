#include "lab/Progress.h"

#include <cstdio>
#include <ostream>

namespace feint::lab {

Progress::Progress(std::ostream* out, std::string name, std::int64_t runs, std::int64_t points)
    : m_out(out),
      m_name(std::move(name)),
      m_runs(runs),
      m_points(points),
      m_start(Clock::now()),
      m_last_print(m_start) {}

double Progress::elapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - m_start).count();
}

void Progress::runDone(std::int64_t rockets, bool point_done) {
    const std::lock_guard<std::mutex> lock(m_mutex);
    ++m_runs_done;
    m_rockets += rockets;
    if (point_done) {
        ++m_points_done;
    }
    const bool last = m_runs_done == m_runs;
    if (last || Clock::now() - m_last_print >= std::chrono::seconds(1)) {
        print(last);
    }
}

void Progress::print(bool last) {
    m_last_print = Clock::now();
    if (m_out == nullptr) {
        return;
    }
    const double elapsed = elapsedSeconds();
    const double left =
        m_runs_done > 0 ? elapsed * static_cast<double>(m_runs - m_runs_done) / m_runs_done : 0.0;
    char line[256];
    std::snprintf(line, sizeof line,
                  "[%s] points %lld/%lld, runs %lld/%lld, rockets %lld, %.0f s elapsed, ~%.0f s "
                  "left",
                  m_name.c_str(), static_cast<long long>(m_points_done),
                  static_cast<long long>(m_points), static_cast<long long>(m_runs_done),
                  static_cast<long long>(m_runs), static_cast<long long>(m_rockets), elapsed, left);
    *m_out << line << (last ? "\n" : "\n") << std::flush;
}

}  // namespace feint::lab
