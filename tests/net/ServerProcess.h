#pragma once

// The real feint-server binary, started on an ephemeral port for a test and stopped with
// SIGTERM at the end. Waits on its output (the URL line) with a timeout, never on a sleep.

#include "TestPaths.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace feint::test {

class ServerProcess {
  public:
    explicit ServerProcess(std::vector<std::string> args) {
        int out[2];
        if (pipe(out) != 0) {
            throw std::runtime_error("pipe failed");
        }
        m_pid = fork();
        if (m_pid == 0) {
            dup2(out[1], STDOUT_FILENO);
            close(out[0]);
            close(out[1]);
            std::vector<std::string> full{std::string(FEINT_BIN_DIR) + "/feint-server", "--port",
                                          "0"};
            full.insert(full.end(), args.begin(), args.end());
            std::vector<char*> argv;
            for (std::string& a : full) {
                argv.push_back(a.data());
            }
            argv.push_back(nullptr);
            execv(argv[0], argv.data());
            _exit(127);
        }
        close(out[1]);
        m_out = fdopen(out[0], "r");
        // The URL line comes first; give a slow machine 60 s.
        char line[512];
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (std::chrono::steady_clock::now() < deadline && fgets(line, sizeof line, m_out)) {
            std::cmatch m;
            if (std::regex_search(line, m, std::regex("http://127\\.0\\.0\\.1:([0-9]+)/"))) {
                m_port = std::stoi(m[1].str());
                break;
            }
        }
        if (m_port == 0) {
            stop();
            throw std::runtime_error("feint-server did not print its URL");
        }
    }

    ~ServerProcess() { stop(); }
    ServerProcess(const ServerProcess&) = delete;
    ServerProcess& operator=(const ServerProcess&) = delete;

    int port() const { return m_port; }
    std::string wsUrl() const { return "ws://127.0.0.1:" + std::to_string(m_port) + "/ws"; }

    /// Sends SIGTERM and waits for the exit; returns the exit status (-1 if it was killed), and
    /// the wall time it took in `took_s`.
    int stop(double* took_s = nullptr) {
        if (m_pid <= 0) {
            return m_status;
        }
        const auto start = std::chrono::steady_clock::now();
        kill(m_pid, SIGTERM);
        int status = 0;
        // Wait up to 10 s, then kill: a server that hangs fails the test, not the suite.
        for (int i = 0; i < 1000; ++i) {
            if (waitpid(m_pid, &status, WNOHANG) == m_pid) {
                m_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
                break;
            }
            usleep(10000);  // polling the child's exit, bounded
            if (i == 999) {
                kill(m_pid, SIGKILL);
                waitpid(m_pid, &status, 0);
                m_status = -1;
            }
        }
        if (took_s != nullptr) {
            *took_s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        m_pid = -1;
        if (m_out != nullptr) {
            fclose(m_out);
            m_out = nullptr;
        }
        return m_status;
    }

  private:
    pid_t m_pid = -1;
    FILE* m_out = nullptr;
    int m_port = 0;
    int m_status = -1;
};

}  // namespace feint::test
