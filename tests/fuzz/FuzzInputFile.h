#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace feint::fuzz {

/// A per-process scratch file in the system's temporary folder, rewritten with each input so
/// that the loaders' own file-reading entry points (not a copy of them) are what gets fuzzed.
/// Removed when the process ends normally.
class FuzzInputFile {
  public:
    /// `suffix` ends the file name (e.g. ".json").
    explicit FuzzInputFile(const std::string& suffix)
        : m_path((std::filesystem::temp_directory_path() /
                  ("feint-fuzz-" + std::to_string(::getpid()) + suffix))
                     .string()) {}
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
    std::string m_path;
};

}  // namespace feint::fuzz
