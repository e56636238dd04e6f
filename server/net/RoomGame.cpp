#include "net/RoomGame.h"

namespace feint::net {

RoomGame::RoomGame(sim::GameRules rules) : m_rules(rules), m_round_end_s(rules.round_s) {}

void RoomGame::fired(protocol::PlayerId player) {
    if (player != 0) {
        ++scoreOf(player).shots;
    }
}

bool RoomGame::hit(protocol::PlayerId shooter, protocol::AvatarId avatar, double health_after,
                   double now_s) {
    if (knockedOut(avatar)) {
        return false;
    }
    const bool knocked = m_rules.knockouts && health_after <= 0.0;
    if (knocked) {
        m_down[avatar] = now_s + m_rules.respawn_s;
    }
    if (shooter != 0) {
        protocol::PlayerScore& s = scoreOf(shooter);
        ++s.hits;
        s.knockouts += knocked ? 1 : 0;
    }
    return knocked;
}

std::vector<protocol::AvatarId> RoomGame::respawnsDue(double now_s) {
    std::vector<protocol::AvatarId> due;
    for (auto it = m_down.begin(); it != m_down.end();) {
        if (it->second <= now_s + 1e-9) {
            due.push_back(it->first);
            it = m_down.erase(it);
        } else {
            ++it;
        }
    }
    return due;
}

void RoomGame::forgetAvatar(protocol::AvatarId avatar) {
    m_down.erase(avatar);
}

void RoomGame::forgetPlayer(protocol::PlayerId player) {
    m_scores.erase(player);
    m_changed.erase(player);
}

std::optional<std::int64_t> RoomGame::round() const {
    if (m_rules.round_s <= 0.0) {
        return std::nullopt;
    }
    return m_round;
}

bool RoomGame::roundTurns(double now_s) {
    if (m_rules.round_s <= 0.0 || now_s + 1e-9 < m_round_end_s) {
        return false;
    }
    while (m_round_end_s <= now_s + 1e-9) {
        ++m_round;
        m_round_end_s += m_rules.round_s;
    }
    m_scores.clear();
    m_changed.clear();
    return true;
}

std::vector<protocol::PlayerScore> RoomGame::takeChangedScores() {
    std::vector<protocol::PlayerScore> out;
    for (const protocol::PlayerId p : m_changed) {
        out.push_back(m_scores.at(p));
    }
    m_changed.clear();
    return out;
}

std::vector<protocol::PlayerScore> RoomGame::scores() const {
    std::vector<protocol::PlayerScore> out;
    for (const auto& [player, score] : m_scores) {
        out.push_back(score);
    }
    return out;
}

protocol::PlayerScore& RoomGame::scoreOf(protocol::PlayerId player) {
    m_changed.insert(player);
    protocol::PlayerScore& s = m_scores[player];
    s.player = player;
    return s;
}

}  // namespace feint::net
