#pragma once

#include "motion/MotionLibrary.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace feint::motion {

/// Reads and validates a motion library file (scenarios/motions/*.json, against
/// motion-library.schema.json, then the graph's own rules). Throws MotionLibraryError whose
/// message starts with the file name and names the clip and field at fault.
MotionLibrary loadMotionLibrary(const std::string& path);

/// Validates and builds a library from a parsed document; `origin` prefixes error messages.
MotionLibrary parseMotionLibrary(const nlohmann::json& document, const std::string& origin);

/// The library as a document that parseMotionLibrary accepts (inverse clips by reference).
nlohmann::json motionLibraryToJson(const MotionLibrary& library, const std::string& source);

/// Writes a library file, numbers rounded to 6 decimals.
void saveMotionLibrary(const MotionLibrary& library, const std::string& source,
                       const std::string& path);

}  // namespace feint::motion
