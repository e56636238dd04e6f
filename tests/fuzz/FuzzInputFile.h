#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace feint::fuzz {

/// A per-process scratch file, rewritten with each input so that the loaders' own file-reading
/// entry points (not a copy of them) are what gets fuzzed. It lives in shared memory (/dev/shm)
/// when the system has it, else in the temporary folder: on a disk file system each rewrite
/// costs a flush (ext4 forces a truncated, rewritten file out on close), which made these
/// targets some fifteen times slower. Removed when the process ends normally.
class FuzzInputFile {
  public:
    /// `suffix` ends the file name (e.g. ".json").
    explicit FuzzInputFile(const std::string& suffix)
        : m_path((folder() / ("feint-fuzz-" + std::to_string(::getpid()) + suffix)).string()) {}
    ~FuzzInputFile() {
        std::error_code ignored;
        std::filesystem::remove(m_path, ignored);
    }
    FuzzInputFile(const FuzzInputFile&) = delete;
    FuzzInputFile& operator=(const FuzzInputFile&) = delete;

    /// Replaces the file's content with `size` bytes from `data`; returns its path.
    const std::string& write(const std::uint8_t* data, std::size_t size) {
        std::ofstream out(m_path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        return m_path;
    }

  private:
    static std::filesystem::path folder() {
        const std::filesystem::path shm("/dev/shm");
        std::error_code ec;
        if (std::filesystem::is_directory(shm, ec) && ::access(shm.c_str(), W_OK) == 0) {
            return shm;
        }
        return std::filesystem::temp_directory_path();
    }

    std::string m_path;
};

}  // namespace feint::fuzz
