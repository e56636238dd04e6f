#include "motion/BvhFile.h"

#include <array>

namespace feint::motion {
namespace {

constexpr std::array<std::string_view, 6> kChannelNames = {
    "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation",
};

}  // namespace

std::string_view bvhChannelName(BvhChannel channel) {
    return kChannelNames[static_cast<std::size_t>(channel)];
}

std::optional<BvhChannel> bvhChannelFromName(std::string_view name) {
    for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
        if (kChannelNames[i] == name) {
            return static_cast<BvhChannel>(i);
        }
    }
    return std::nullopt;
}

int BvhFile::jointIndex(std::string_view name) const {
    for (std::size_t i = 0; i < joints.size(); ++i) {
        if (joints[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

}  // namespace feint::motion
