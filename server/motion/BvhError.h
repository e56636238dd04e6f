#pragma once

#include <stdexcept>
#include <string>

namespace feint::motion {

/// A BVH file, or a BVH name map, that cannot be imported. The message starts with the file
/// (origin) and, where the fault sits on one line, "line N"; it names the joint, part or field.
class BvhError : public std::runtime_error {
  public:
    /// `line` is 1-based; 0 when the fault is not on one line (a map field, a missing joint).
    BvhError(const std::string& origin, int line, const std::string& what)
        : std::runtime_error(origin + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                             ": " + what),
          m_line(line) {}

    /// The 1-based line at fault, or 0.
    int line() const { return m_line; }

  private:
    int m_line;
};

}  // namespace feint::motion
