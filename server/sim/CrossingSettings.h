#pragma once

namespace feint::sim {

/// How the crossing's two groups stand (CrossingGroups): `size` avatars a group, `abreast` wide
/// and size / abreast deep, spacing_m apart, their fronts gap_m apart. The lab's crossing
/// experiment and a room's script.crossing (RoomScenario) both give these.
struct CrossingSettings {
    int size = 20;  ///< avatars a group
    int abreast = 4;
    float spacing_m = 1.5f;
    float gap_m = 12.0f;
};

}  // namespace feint::sim
