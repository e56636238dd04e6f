#include "net/Subscriptions.h"

#include "protocol/PoseCodec.h"

#include <catch2/catch.hpp>

#include <variant>

using feint::net::Subscriptions;
namespace protocol = feint::protocol;

namespace {

protocol::PoseSnapshot snapshotOf(int avatars, std::uint32_t time_ms) {
    protocol::PoseSnapshot s;
    s.time_ms = time_ms;
    for (int i = 0; i < avatars; ++i) {
        protocol::AvatarPose pose;
        pose.avatar = static_cast<protocol::AvatarId>(i);
        pose.root_m = {0.5f * i + time_ms / 1000.0f, 0.95f, 0.0f};
        s.avatars.push_back(pose);
    }
    return s;
}

}  // namespace

TEST_CASE("Subscriptions: poses are due at their rate from the subscription on, never at rate 0") {
    Subscriptions sub;
    CHECK_FALSE(sub.posesDue(0.0));
    protocol::SubscribePoses poses;
    poses.rate_hz = 10;
    poses.avatars = {4, 2};
    sub.subscribe(poses, 1.0);
    CHECK(sub.poseAvatars() == std::vector<protocol::AvatarId>{4, 2});
    CHECK(sub.posesDue(1.0));
    CHECK_FALSE(sub.posesDue(1.05));
    CHECK(sub.posesDue(1.1));
    poses.rate_hz = 0;
    sub.subscribe(poses, 1.2);
    CHECK_FALSE(sub.posesDue(5.0));
}

TEST_CASE(
    "Subscriptions: version 6 gets format 1, version 7 a chain of predicted frames that "
    "starts over at a keyframe") {
    Subscriptions sub;
    protocol::SubscribePoses poses;
    poses.rate_hz = 30;
    sub.subscribe(poses, 0.0);
    const std::string old = sub.encodePoses(snapshotOf(3, 0), 6);
    CHECK(old.size() == protocol::kPoseHeaderBytes + 3 * protocol::kPoseAvatarBytes);
    protocol::PoseStreamDecoder decoder;
    const auto keyOf = [&](const std::string& bytes) {
        const auto r = decoder.decode(bytes);
        REQUIRE(std::holds_alternative<protocol::PoseStreamFrame>(r));
        return std::get<protocol::PoseStreamFrame>(r).key;
    };
    CHECK(keyOf(sub.encodePoses(snapshotOf(3, 0), 7)));
    CHECK_FALSE(keyOf(sub.encodePoses(snapshotOf(3, 33), 7)));
    sub.restartPoses();
    CHECK(keyOf(sub.encodePoses(snapshotOf(3, 67), 7)));
    sub.subscribe(poses, 0.1);  // subscribing again starts over too
    CHECK(keyOf(sub.encodePoses(snapshotOf(3, 100), 7)));
}

TEST_CASE("Subscriptions: a tree subscription is due at its rate until its avatar is gone") {
    Subscriptions sub;
    protocol::SubscribeTree tree;
    tree.avatar = 7;
    tree.rate_hz = 5;
    tree.max_nodes = 64;
    sub.subscribe(tree, 2.0);
    CHECK(sub.treeAvatar() == 7);
    CHECK(sub.treeMaxNodes() == 64);
    CHECK(sub.treeDue(2.0));
    CHECK_FALSE(sub.treeDue(2.1));
    CHECK(sub.treeDue(2.2));
    sub.endTree();
    CHECK_FALSE(sub.treeDue(10.0));
}
