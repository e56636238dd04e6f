#pragma once

#include "motion/BvhFile.h"

#include <string>
#include <string_view>

namespace feint::motion {

/// Limits that keep a hostile or broken file from exhausting the server (all inclusive).
struct BvhParserSettings {
    int max_depth = 64;                       ///< deepest JOINT nesting below the ROOT
    int max_joints = 512;                     ///< joints and End Sites together
    int max_frames = 200000;                  ///< "Frames:" (about 28 minutes at 120 fps)
    double min_frame_time_s = 1e-4;           ///< "Frame Time:" (10 kHz)
    double max_frame_time_s = 1.0;            ///< "Frame Time:" (1 Hz)
    double max_abs_position = 1e6;            ///< OFFSET and position channels (file units)
    double max_abs_rotation = 1e5;            ///< rotation channels (degrees)
    std::size_t max_file_bytes = 512u << 20;  ///< loadBvh refuses larger files (bytes)
};

/// Parses Biovision BVH text: one ROOT, any channel order per joint, End Sites, LF, CRLF or
/// CR line ends (mixed), numbers with or without a leading zero. Every field is checked; a
/// fault throws BvhError naming `origin`, the line and the joint or field. Never recurses.
BvhFile parseBvh(std::string_view text, const std::string& origin,
                 const BvhParserSettings& settings = {});

/// Reads and parses a BVH file (see parseBvh); errors name the path.
BvhFile loadBvh(const std::string& path, const BvhParserSettings& settings = {});

}  // namespace feint::motion
