#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace feint::motion {

/// One animated degree of freedom of a BVH joint.
enum class BvhChannel : std::uint8_t {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation,
};

/// The BVH spelling of a channel ("Zrotation").
std::string_view bvhChannelName(BvhChannel channel);

/// The channel of a BVH spelling, if any (case-sensitive, as the format is).
std::optional<BvhChannel> bvhChannelFromName(std::string_view name);

/// One joint of a BVH hierarchy (the ROOT, a JOINT, or an End Site).
struct BvhJoint {
    std::string name;                  ///< unique; an End Site is named "<parent name>/End Site"
    int parent = -1;                   ///< index of the parent joint; -1 for the root
    glm::dvec3 offset{0.0};            ///< position in the parent's frame (file units)
    std::vector<BvhChannel> channels;  ///< in file order; empty for an End Site
    int first_channel = 0;             ///< index of its first value in a motion line
    bool end_site = false;             ///< true for an End Site (no channels, no children)
    int line = 0;                      ///< line of its ROOT/JOINT/End Site keyword
};

/// A parsed, validated BVH file: the hierarchy (parents before children) and the motion.
struct BvhFile {
    std::vector<BvhJoint> joints;
    int channel_count = 0;       ///< values per motion line
    int frame_count = 0;         ///< number of frames ("Frames:")
    double frame_time_s = 0.0;   ///< seconds between frames ("Frame Time:")
    std::vector<double> values;  ///< frame_count * channel_count values, frame by frame
    int first_motion_line = 0;   ///< line of frame 0's values (for error messages)

    /// Index of a joint by name, or -1.
    int jointIndex(std::string_view name) const;

    /// The values of one frame (channel_count of them).
    const double* frame(int index) const {
        return values.data() + static_cast<std::size_t>(index) * channel_count;
    }

    /// Seconds from frame 0 to the last frame.
    double durationSeconds() const { return (frame_count - 1) * frame_time_s; }
};

}  // namespace feint::motion
