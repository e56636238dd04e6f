#pragma once

#include "motion/BodyPart.h"
#include "motion/MotionLibrary.h"
#include "motion/Pose.h"

#include <string>
#include <vector>

namespace feint::motion {

/// One captured take (start, walk, stop), retargeted onto the figure at the library's rate.
struct MocapTake {
    std::string name;
    std::vector<Pose> frames;
};

/// How a walking library is cut from takes (server/motion/README.md, "A walking library from
/// motion capture").
struct MocapWalkSettings {
    float fps = 30.0f;
    int blend_frames = 4;
    /// A foot is planted when its sole is within this of its height at rest (the median of its
    /// height over the frames it moves slowly) and it moves slower than `contact_speed_mps` on
    /// the ground.
    float contact_m = 0.04f;
    float contact_speed_mps = 0.4f;
    /// A stance shorter than this is a brush of the floor, not a step (frames).
    int min_stance_frames = 3;
    /// Heel strikes closer than this (frames), or of the same foot as the one before, are not
    /// counted: a step alternates the feet.
    int min_step_frames = 6;
    /// The figure stands when both feet are planted, the root moves slower than this and stands
    /// at least `upright_share` of its median height over the take (not a crouch).
    float stand_speed_mps = 0.25f;
    float upright_share = 0.9f;
    /// Frames of a standing clip (before the blend's).
    int stand_frames = 8;
    /// Clips of different takes join when their blend windows are this close by the pose
    /// distance (PoseDistance.h), as the motion graph's exits do.
    float max_joint_gap_m = 0.12f;
};

enum class MocapCutKind { Stand, Start, Step, Stop };

/// Where one clip of the library was cut from.
struct MocapCut {
    int clip = 0;  ///< its id in the library
    int take = 0;  ///< index into the takes
    MocapCutKind kind = MocapCutKind::Step;
    int first = 0;  ///< first frame of the take
    int end = 0;    ///< one past its last frame (the last `blend_frames` are the blend's)
    BodyPart stance = BodyPart::FootLeft;  ///< a step's: the foot planted at its first frame
    bool inverse = false;  ///< played backwards (the clip is that of the same frames' inverse)
};

/// One transition of the library found by the pose distance (beside the chains of the takes).
struct MocapLink {
    int from = 0;
    int to = 0;
    float joint_gap_m = 0.0f;
};

struct MocapWalk {
    MotionLibrary library;
    std::vector<MocapCut> cuts;       ///< one per clip, in id order
    std::vector<MocapLink> links;     ///< the transitions the pose distance found (not the chains)
    std::vector<int> floor_shift_cm;  ///< per take: how far its root was lowered to the floor
};

/// A walking library from takes that each stand still, walk and stand still again: each take
/// is cut at its heel strikes (where a foot's stance begins, the feet by turns) into a standing
/// clip, the start, one clip per step and the stop, then a standing clip again, and each clip
/// of its walk is also played backwards (so that a figure that stopped walks back, since a
/// capture's final pose is its own). Clips that follow one another in a take go on seamlessly;
/// any clip also ends into any other whose blend windows are within `max_joint_gap_m` by the
/// pose distance. Standing clips are closed into loops (they play on in place). The first
/// standing clip is named "Stand". Throws MotionLibraryError naming the take when a take does
/// not stand still before and after its walk or holds fewer than two heel strikes.
MocapWalk buildMocapWalk(const std::vector<MocapTake>& takes, const MocapWalkSettings& settings);

const char* mocapCutKindName(MocapCutKind kind);

}  // namespace feint::motion
