#pragma once

#include <condition_variable>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace feint::net {

/// The file of --record: lines handed over by any thread (every room's tick thread records the
/// inputs it applies), written by one writer thread in the order they were handed over. A tick
/// never waits for the disk, and no two threads ever touch the stream.
class RecordFile {
  public:
    /// Opens (truncates) the file; throws std::runtime_error when it cannot be written.
    explicit RecordFile(const std::string& path);
    /// Writes what is queued and closes.
    ~RecordFile();
    RecordFile(const RecordFile&) = delete;
    RecordFile& operator=(const RecordFile&) = delete;

    /// Queues one line (without its newline); thread-safe.
    void append(std::string line);
    /// Writes every line queued so far, closes the file and ends the writer; lines appended
    /// after it are dropped. Idempotent.
    void close();

  private:
    void run();

    std::ofstream m_out;  // the writer thread's alone, until it has ended
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::vector<std::string> m_queue;  // under m_mutex
    bool m_closing = false;            // under m_mutex
    std::thread m_writer;
};

}  // namespace feint::net
