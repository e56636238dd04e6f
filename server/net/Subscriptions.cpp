#include "net/Subscriptions.h"

#include "protocol/PoseCodec.h"

namespace feint::net {

void Subscriptions::subscribe(const protocol::SubscribePoses& sub, double now_s) {
    m_pose_rate_hz = sub.rate_hz;
    m_pose_avatars = sub.avatars;
    m_next_pose_s = now_s;
    m_poses.reset();  // a new subscription starts with a key frame
}

void Subscriptions::subscribe(const protocol::SubscribeTree& sub, double now_s) {
    m_tree_avatar = sub.avatar;
    m_tree_rate_hz = sub.rate_hz;
    m_tree_max_nodes = sub.max_nodes;
    m_next_tree_s = now_s;
}

std::string Subscriptions::encodePoses(const protocol::PoseSnapshot& snapshot, int version) {
    return version >= 7 ? m_poses.encode(snapshot) : protocol::encodePoseSnapshot(snapshot);
}

bool Subscriptions::due(int rate_hz, double& next_s, double now_s) {
    if (rate_hz <= 0 || now_s + 1e-9 < next_s) {
        return false;
    }
    next_s = now_s + 1.0 / rate_hz;
    return true;
}

}  // namespace feint::net
