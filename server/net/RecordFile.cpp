#include "net/RecordFile.h"

#include <stdexcept>

namespace feint::net {

RecordFile::RecordFile(const std::string& path) : m_out(path) {
    if (!m_out) {
        throw std::runtime_error(path + ": cannot be written");
    }
    m_writer = std::thread([this] { run(); });
}

RecordFile::~RecordFile() {
    close();
}

void RecordFile::append(std::string line) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_closing) {
            return;
        }
        m_queue.push_back(std::move(line));
    }
    m_wake.notify_one();
}

void RecordFile::close() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_closing = true;
    }
    m_wake.notify_one();
    if (m_writer.joinable()) {
        m_writer.join();
    }
}

void RecordFile::run() {
    std::vector<std::string> batch;
    for (;;) {
        bool closing = false;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [this] { return m_closing || !m_queue.empty(); });
            batch.swap(m_queue);
            closing = m_closing;
        }
        for (const std::string& line : batch) {
            m_out << line << '\n';
        }
        batch.clear();
        if (closing) {
            break;
        }
    }
    m_out.close();
}

}  // namespace feint::net
