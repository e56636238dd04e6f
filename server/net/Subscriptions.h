#pragma once

#include "protocol/ClientMessages.h"
#include "protocol/PoseSnapshot.h"
#include "protocol/PoseStreamCodec.h"

#include <string>
#include <vector>

namespace feint::net {

/// What one session asked for beside the stream (protocol/README.md, `sub_pose`, `sub_tree`):
/// sampled poses of some or all avatars at a rate, and one avatar's motion tree for the debug
/// overlay at a rate. The room asks each tick which are due, builds them, and has the poses
/// encoded here: protocol 7 codes each pose frame against the session's one before.
class Subscriptions {
  public:
    /// A new pose subscription (rate 0 ends it); its first frame is due now, and is a key
    /// frame.
    void subscribe(const protocol::SubscribePoses& sub, double now_s);
    /// A new tree subscription (rate 0 ends it); its first message is due now.
    void subscribe(const protocol::SubscribeTree& sub, double now_s);

    /// Whether a pose frame is due at now_s; if so the next is scheduled a period later.
    bool posesDue(double now_s) { return due(m_pose_rate_hz, m_next_pose_s, now_s); }
    /// The avatars whose poses are asked for, in the order asked; empty: every avatar.
    const std::vector<protocol::AvatarId>& poseAvatars() const { return m_pose_avatars; }
    /// A snapshot as the session's protocol version sends it: format 1 up to version 6, a
    /// predicted frame (format 2) from version 7.
    std::string encodePoses(const protocol::PoseSnapshot& snapshot, int version);
    /// A keyframe went to the session: its next pose frame starts the chain over (a session
    /// that skipped frames as a slow consumer is resynchronised with a keyframe).
    void restartPoses() { m_poses.reset(); }

    /// Whether a tree message is due at now_s; if so the next is scheduled a period later.
    bool treeDue(double now_s) { return due(m_tree_rate_hz, m_next_tree_s, now_s); }
    protocol::AvatarId treeAvatar() const { return m_tree_avatar; }
    int treeMaxNodes() const { return m_tree_max_nodes; }
    /// The tree's avatar is gone (a reset): the subscription ends.
    void endTree() { m_tree_rate_hz = 0; }

  private:
    static bool due(int rate_hz, double& next_s, double now_s);

    int m_pose_rate_hz = 0;
    std::vector<protocol::AvatarId> m_pose_avatars;
    double m_next_pose_s = 0.0;
    protocol::PoseStreamEncoder m_poses;
    int m_tree_rate_hz = 0;
    protocol::AvatarId m_tree_avatar = 0;
    int m_tree_max_nodes = 256;
    double m_next_tree_s = 0.0;
};

}  // namespace feint::net
