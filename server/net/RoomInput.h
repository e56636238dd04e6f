#pragma once

#include "protocol/ClientMessages.h"

#include <cstdint>
#include <memory>
#include <string>

namespace feint::net {

/// An intent recorded by the network thread for a room; the room's tick applies it (clients
/// only ever record intent; the tick decides).
struct RoomInput {
    enum class Kind {
        Join,     ///< a session entered the room (message: its Hello)
        Leave,    ///< a session left
        Message,  ///< an input message of a joined session (cmd, cam, fire, sub_*, op_*)
        Resync    ///< a session caught up after skipped updates: send it a keyframe
    };
    Kind kind = Kind::Message;
    std::uint64_t session = 0;
    protocol::ClientMessage message;
};

/// What a room hands to the network thread: one encoded frame for one session, or for every
/// session of the room (session 0). Encoded once, shared by all recipients.
struct RoomOutput {
    std::uint64_t session = 0;
    std::shared_ptr<const std::string> payload;
    bool binary = false;
    /// A state update that a slow client may skip (a keyframe follows when it catches up).
    bool droppable = false;
    /// Close the session after this frame (a refused hello).
    bool close_after = false;
    /// The session joined: it now receives the room's broadcasts.
    bool joined = false;
    /// With `joined`: the session gets a stream of its own (frames addressed to it), not the
    /// room's broadcasts (an interest, protocol 6).
    bool own_stream = false;
    /// A keyframe (or a part of one) for the session: the whole state. A session whose
    /// droppable frames were skipped gets them again from here (continuations need the segments
    /// before them, so nothing droppable goes out between a skip and the next keyframe).
    bool keyframe = false;
    /// Protocol version: of a broadcast, the only version of the sessions it is for (0: every
    /// session); of a `joined` frame, the version the session speaks.
    int version = 0;
};

}  // namespace feint::net
