#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace feint::lab {

/// What kind of data file a document is, told by its content.
enum class DataFileKind { MotionLibrary, Scene };

/// Validates scene and motion library files (a motion library has "format":
/// "feint-motion-library"; anything else is read as a scene). Prints "ok FILE" to out for each
/// good file and each error (naming file, object and field) to err; returns the process exit
/// code: 0 when every file is good, 1 otherwise.
int runCheck(const std::vector<std::string>& files, std::ostream& out, std::ostream& err);

/// Adds the `check FILE...` subcommand to the lab's command line.
void addCheckCommand(CLI::App& app);

}  // namespace feint::lab
