#pragma once

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <string>

namespace feint::lab {

/// Progress of a long run on a stream (stderr): runs done, points done, rockets so far, time
/// elapsed and an estimate of the time left; at most one line a second, and a last one.
/// Safe to call from several threads.
class Progress {
  public:
    Progress(std::ostream* out, std::string name, std::int64_t runs, std::int64_t points);

    /// One run finished; `rockets` is how many rockets it saw end, `point_done` whether it was
    /// the last run of its point.
    void runDone(std::int64_t rockets, bool point_done);
    /// Seconds since construction.
    double elapsedSeconds() const;

  private:
    using Clock = std::chrono::steady_clock;
    void print(bool last);

    std::ostream* m_out;
    std::string m_name;
    std::int64_t m_runs;
    std::int64_t m_points;
    std::int64_t m_runs_done = 0;
    std::int64_t m_points_done = 0;
    std::int64_t m_rockets = 0;
    Clock::time_point m_start;
    Clock::time_point m_last_print;
    std::mutex m_mutex;
};

}  // namespace feint::lab
