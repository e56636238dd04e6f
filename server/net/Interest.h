#pragma once

#include "net/Stream.h"
#include "protocol/ServerMessages.h"

#include <glm/vec2.hpp>

#include <cstddef>
#include <optional>
#include <unordered_set>
#include <vector>

namespace feint::net {

/// How far a client's interest reaches (the room file's `stream`; protocol/README.md,
/// "Interest"): the avatars within `radius_m` of its centre, kept until beyond `keep_m`, the
/// nearest `max_avatars` at most; with a byte budget, fewer while its stream costs more.
struct InterestRules {
    double radius_m = 60.0;
    double keep_m = 65.0;
    std::size_t max_avatars = 256;
    double budget_bytes_per_s = 0.0;  ///< 0: none
};

/// The fewest avatars a byte budget narrows an interest to.
inline constexpr std::size_t kInterestMinAvatars = 16;

/// What one update of an interest changed: the avatars that came into it and those that left.
struct InterestChange {
    std::vector<protocol::AvatarId> entered;  ///< by id
    std::vector<protocol::AvatarId> far;      ///< by id
};

/// The avatars a client of protocol 6 holds, by protocol id: those of its interest, as its
/// stream told it (a keyframe holds them all; each update enters the near and drops the far).
class Interest {
  public:
    /// Every avatar that has a position in `positions` (by id), as after a keyframe.
    void holdAll(const std::vector<std::optional<glm::vec2>>& positions);
    /// Takes the interest again at `now_s` around `centre` (none: the whole room, uncapped) from
    /// every avatar's position (by id; none for an id without an avatar), and holds what it
    /// gives. With a budget, the cap follows the bytes sent since the update before (sent()):
    /// over the budget it narrows in proportion, down to kInterestMinAvatars; under 80% of it
    /// it widens by an eighth, up to max_avatars.
    InterestChange update(const std::vector<std::optional<glm::vec2>>& positions,
                          const std::optional<glm::vec2>& centre, const InterestRules& rules,
                          double now_s = 0.0);
    /// Bytes of the client's stream sent since the last update.
    void sent(std::size_t bytes) { m_bytes += bytes; }
    /// The most avatars it holds now (max_avatars, or fewer under a byte budget).
    std::size_t cap() const { return m_cap; }
    /// The stream's bytes a second, smoothed over about a second (with a budget).
    double bytesPerSecond() const { return m_rate; }
    bool holds(protocol::AvatarId id) const { return id < m_held.size() && m_held[id] != 0; }
    /// An avatar removed from the room: the client drops it with the `rm` it gets.
    void drop(protocol::AvatarId id);
    /// The rockets in flight that a keyframe gave the client: their ends follow.
    void holdRockets(const std::vector<protocol::RocketId>& in_flight);
    /// Whether the client gets a rocket launched now: its own (fired by `player`), or one whose
    /// flight passes within reach() of the centre (any, without a centre). A rocket it gets, it
    /// gets the end of.
    bool takesLaunch(const protocol::RocketLaunched& launch, protocol::PlayerId player);
    /// How far from the centre rockets matter: 5 m beyond the farthest avatar held, at most
    /// keep_m (as of the last update).
    double reach() const { return m_reach; }
    /// Whether the client gets a rocket's end: of a rocket whose launch (or keyframe) it got.
    bool takesEnd(protocol::RocketId rocket);
    /// How many avatars the client holds.
    std::size_t held() const { return m_count; }

  private:
    std::vector<char> m_held;
    std::size_t m_count = 0;
    std::optional<glm::vec2> m_centre;  // of the last update
    double m_reach = 0.0;
    std::size_t m_cap = 0;          // 0: max_avatars (no update under a budget yet)
    std::size_t m_bytes = 0;        // sent since the last update
    double m_last_update_s = -1.0;  // -1: none since the keyframe (its burst is not counted)
    double m_rate = 0.0;
    std::unordered_set<protocol::RocketId> m_rockets;  // in flight, as the client knows them
};

/// Version 6's tick (`tick`, forVersion's) for client `player` of interest `interest` (already
/// updated by `change`): everything of the avatars it holds from before the tick, the rockets
/// that fly near it (Interest::takesLaunch) and their ends, the rest of
/// the room's events, then a spawn with all its segments for each avatar that entered
/// (`entered_spawns`, `entered_segments`), and `far` for those that left. An avatar `rm`
/// removes is dropped from `interest`.
VersionedTick forInterest(const VersionedTick& tick, Interest& interest,
                          const InterestChange& change,
                          const std::vector<protocol::AvatarSpawned>& entered_spawns,
                          const std::vector<protocol::SegmentEvent>& entered_segments,
                          protocol::PlayerId player);

}  // namespace feint::net
