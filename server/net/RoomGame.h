#pragma once

#include "protocol/ServerMessages.h"
#include "protocol/WireTypes.h"
#include "sim/RoomScenario.h"

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace feint::net {

/// The shooter as a game: who is knocked out and when they respawn, each player's score, the
/// round. The room feeds it what happened (fires, the world's hits) and does what it answers
/// (knock out, respawn); nothing here touches the world. Deterministic in the room's time.
class RoomGame {
  public:
    explicit RoomGame(sim::GameRules rules = {});

    const sim::GameRules& rules() const { return m_rules; }

    /// A player's rocket flies (its fire was accepted).
    void fired(protocol::PlayerId player);
    /// A rocket of `shooter` (0: the server's launcher) hit `avatar` at `now_s`, leaving it
    /// `health_after`. A hit on a knocked-out avatar scores nothing. True when the hit knocks
    /// the avatar out: it lies until respawn_s later.
    bool hit(protocol::PlayerId shooter, protocol::AvatarId avatar, double health_after,
             double now_s);
    /// Whether an avatar is knocked out.
    bool knockedOut(protocol::AvatarId avatar) const { return m_down.count(avatar) != 0; }
    /// The knocked-out avatars whose respawn is due by `now_s`, in id order; they stand again.
    std::vector<protocol::AvatarId> respawnsDue(double now_s);
    /// Puts off a due respawn until `at_s` (its spawn point was taken): the avatar lies on.
    void respawnLater(protocol::AvatarId avatar, double at_s) { m_down[avatar] = at_s; }
    /// Forgets an avatar (removed, or the world rebuilt).
    void forgetAvatar(protocol::AvatarId avatar);
    /// Forgets a player who left: its score is dropped.
    void forgetPlayer(protocol::PlayerId player);

    /// The round playing (1 from the start; none without rounds) and when it ends (seconds).
    std::optional<std::int64_t> round() const;
    double roundEnd_s() const { return m_round_end_s; }
    /// True when `now_s` reaches the round's end: the next round begins, every score is zero.
    bool roundTurns(double now_s);

    /// The scores changed since the last call, by player.
    std::vector<protocol::PlayerScore> takeChangedScores();
    /// Every score that is not all zero, by player.
    std::vector<protocol::PlayerScore> scores() const;

  private:
    protocol::PlayerScore& scoreOf(protocol::PlayerId player);

    sim::GameRules m_rules;
    std::map<protocol::AvatarId, double> m_down;  ///< knocked-out avatars: their respawn time
    std::map<protocol::PlayerId, protocol::PlayerScore> m_scores;
    std::set<protocol::PlayerId> m_changed;
    std::int64_t m_round = 1;
    double m_round_end_s = 0.0;
};

}  // namespace feint::net
