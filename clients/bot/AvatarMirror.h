#pragma once

#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"
#include "motion/Pose.h"
#include "protocol/ContinuationCodec.h"
#include "protocol/ServerMessages.h"

#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace feint::bot {

/// The client's copy of every avatar's segment stream (keyframe, `seg` events and continuations),
/// from which it evaluates poses itself with the motion library, exactly as the server does
/// (motion::segmentPose on the segment playing at a time and the one before it).
///
/// The stream leaves out predictable segments (protocol 2): when time reaches the start of a
/// segment's successor and no segment was sent for it, a clip with `goes_on` is followed by
/// that clip, at the segment's start plus its advance, where its successors stand. A segment
/// that arrives replaces every one at or after its start, these implicit ones included.
class AvatarMirror {
  public:
    /// How far apart (seconds) two start times may be and still be the same: wire times are
    /// whole milliseconds, implicit ones are not.
    static constexpr double kSameStartS = 0.002;

    /// Replaces everything with a keyframe's avatars and segments; a keyframe part after the
    /// first (`part` > 0) adds to what the earlier parts gave.
    void applyKeyframe(const protocol::Keyframe& keyframe);
    /// Applies one tick's events (spawned, segments, removed).
    void applyEvents(const protocol::Events& events);
    /// Applies a tick's continuations (protocol 3): each avatar's clip follows the held segment
    /// (implicit ones added) whose successor starts at the record's time, within kSameStartS.
    /// The first record that names an unknown avatar or an end no segment has is the error
    /// returned (the stream was lost); the others are applied.
    std::optional<std::string> applyContinuations(const motion::MotionLibrary& library,
                                                  const protocol::ContinuationFrame& frame);

    /// Avatar ids present, ascending.
    std::vector<protocol::AvatarId> avatars() const;
    /// Whether the avatar is present and has at least one segment.
    bool has(protocol::AvatarId avatar) const;
    /// Start time (seconds, room clock) of the avatar's last known segment.
    std::optional<double> lastSegmentStart(protocol::AvatarId avatar) const;

    /// The avatar's world pose at room time `time_s` (seconds), its implicit segments added up
    /// to then; none if it is unknown or has no segment that started by then.
    std::optional<motion::Pose> poseAt(const motion::MotionLibrary& library,
                                       protocol::AvatarId avatar, double time_s);
    /// The centre of one part's collision box at `time_s` (what the server's launcher aims at).
    std::optional<glm::vec3> partCentreAt(const motion::MotionLibrary& library,
                                          protocol::AvatarId avatar, int part, double time_s);
    /// Adds the avatar's implicit segments that start by `time_s`: after every segment whose
    /// clip goes on and whose successor was not sent (also between two sent ones).
    void extend(const motion::MotionLibrary& library, protocol::AvatarId avatar, double time_s);
    /// The avatar's segments, sent and implicit, in start order (empty if unknown).
    std::vector<motion::MotionSegment> segments(protocol::AvatarId avatar) const;

    /// Drops segments that ended before `time_s` (keeps the one before the playing one).
    void forgetBefore(double time_s);

  private:
    /// Adds a segment to an avatar's list: it replaces every held one at or after its start.
    static void add(std::vector<motion::MotionSegment>& list, const motion::MotionSegment& s);
    void addSegment(const protocol::SegmentEvent& segment, std::int64_t message_time_ms);

    std::map<protocol::AvatarId, std::vector<motion::MotionSegment>> m_segments;
};

/// A protocol segment event as a motion segment: start at the message time plus the offset.
motion::MotionSegment toMotionSegment(const protocol::SegmentEvent& segment,
                                      std::int64_t message_time_ms);

}  // namespace feint::bot
