#pragma once

#include "FieldRules.h"
#include "protocol/ClientMessages.h"
#include "protocol/ServerMessages.h"

// Private to the codec: the one list of fields per message (wire name, meaning name, rule),
// read by FieldReader and written by TextWriter (the wire) and MeaningWriter.
// protocol/js/messages.js holds the same lists; protocol/README.md and protocol/schemas/ document
// them. Change all four together.
namespace feint::protocol::detail {

template <class M>
struct Fields;

// Declares the field list of Type; the braces that follow hold it, visiting `m` with `v`.
#define FEINT_FIELDS(Type)                \
    template <>                           \
    struct Fields<Type> {                 \
        template <class V>                \
        static void visit(V& v, Type& m); \
    };                                    \
    template <class V>                    \
    void Fields<Type>::visit(V& v, Type& m)

FEINT_FIELDS(Hello) {
    v.versions("v", "versions", m.versions);
    v.enumeration("role", "role", m.role, kRoleNames);
    v.string("room", "room", m.room, kRoomRule);
    v.optString("name", "name", m.name, kNameRule);
    v.optInteger("a", "avatar", m.avatar, 0, kMaxId16);
    v.optString("token", "token", m.token, kTokenRule);
}

FEINT_FIELDS(Ping) {
    v.integer("id", "id", m.id, 0, kMaxU32);
    v.integer("ct", "client_time_ms", m.client_time_ms, 0, kMaxSafeInt);
}

FEINT_FIELDS(CameraPose) {
    v.integer("seq", "seq", m.seq, 0, kMaxU32);
    v.template fixedVec<3>("p", "position_m", m.position_m, kMetres, -kMaxMillimetres,
                           kMaxMillimetres);
    v.fixed("yaw", "yaw_rad", m.yaw_rad, kRadians, -kMaxYaw, kMaxYaw);
    v.fixed("pitch", "pitch_rad", m.pitch_rad, kRadians, -kMaxPitch, kMaxPitch);
}

FEINT_FIELDS(FireRequest) {
    v.integer("seq", "seq", m.seq, 0, kMaxU32);
    v.template fixedVec<3>("p", "origin_m", m.origin_m, kMetres, -kMaxMillimetres, kMaxMillimetres);
    v.fixed("yaw", "yaw_rad", m.yaw_rad, kRadians, -kMaxYaw, kMaxYaw);
    v.fixed("pitch", "pitch_rad", m.pitch_rad, kRadians, -kMaxPitch, kMaxPitch);
}

FEINT_FIELDS(PilotInput) {
    v.integer("seq", "seq", m.seq, 0, kMaxU32);
    v.enumeration("c", "command", m.command, kCommandNames);
    v.fixed("vy", "view_yaw_rad", m.view_yaw_rad, kRadians, -kMaxYaw, kMaxYaw);
}

FEINT_FIELDS(SubscribePoses) {
    v.integer("hz", "rate_hz", m.rate_hz, 0, 30);
    v.intList("a", "avatars", m.avatars, 0, kMaxId16, 256);
}

FEINT_FIELDS(SubscribeTree) {
    v.integer("a", "avatar", m.avatar, 0, kMaxId16);
    v.integer("hz", "rate_hz", m.rate_hz, 0, 10);
    v.integer("max", "max_nodes", m.max_nodes, 1, 512);
}

FEINT_FIELDS(CreateRoom) {
    v.string("token", "token", m.token, kTokenRule);
    v.string("room", "room", m.room, kRoomRule);
    v.string("scene", "scene", m.scene, kSceneRule);
}

FEINT_FIELDS(ResetRoom) {
    v.string("token", "token", m.token, kTokenRule);
    v.string("room", "room", m.room, kRoomRule);
}

FEINT_FIELDS(FillRoom) {
    v.string("token", "token", m.token, kTokenRule);
    v.string("room", "room", m.room, kRoomRule);
    v.integer("n", "avatar_count", m.avatar_count, 0, 10000);
}

FEINT_FIELDS(SpawnAvatar) {
    v.string("token", "token", m.token, kTokenRule);
    v.string("room", "room", m.room, kRoomRule);
    v.template fixedVec<2>("p", "position_m", m.placement.position_m, kMetres, -kMaxMillimetres,
                           kMaxMillimetres);
    v.fixed("y", "yaw_rad", m.placement.yaw_rad, kRadians, -kMaxYaw, kMaxYaw);
}

FEINT_FIELDS(Welcome) {
    v.integer("v", "version", m.version, 1, 65535);
    v.enumeration("role", "role", m.role, kRoleNames);
    v.string("room", "room", m.room, kRoomRule);
    v.integer("pl", "player", m.player, 1, kMaxId16);
    v.optInteger("a", "avatar", m.avatar, 0, kMaxId16);
    v.integer("t", "server_time_ms", m.server_time_ms, 0, kMaxU32);
    v.integer("hz", "tick_hz", m.tick_hz, 1, 1000);
    v.string("lib", "library_url", m.library_url, kUrlRule);
    v.string("scene", "scene_url", m.scene_url, kUrlRule);
    v.template fixedVec<3>("bmin", "bounds_min_m", m.bounds_min_m, kMetres, -kMaxMillimetres,
                           kMaxMillimetres);
    v.template fixedVec<3>("bmax", "bounds_max_m", m.bounds_max_m, kMetres, -kMaxMillimetres,
                           kMaxMillimetres);
}

FEINT_FIELDS(Pong) {
    v.integer("id", "id", m.id, 0, kMaxU32);
    v.integer("ct", "client_time_ms", m.client_time_ms, 0, kMaxSafeInt);
    v.integer("t", "server_time_ms", m.server_time_ms, 0, kMaxU32);
}

// A tuple on the wire: [a, c, dt, x, z, y(, b)].
FEINT_FIELDS(SegmentEvent) {
    v.integer("a", "avatar", m.avatar, 0, kMaxId16);
    v.integer("c", "clip", m.clip, 0, 65535);
    v.integer("dt", "start_offset_ms", m.start_offset_ms, -kMaxOffsetMs, kMaxOffsetMs);
    v.fixed("x", "x_m", m.start.position_m.x, kMetres, -kMaxMillimetres, kMaxMillimetres);
    v.fixed("z", "z_m", m.start.position_m.y, kMetres, -kMaxMillimetres, kMaxMillimetres);
    v.fixed("y", "yaw_rad", m.start.yaw_rad, kRadians, -kMaxYaw, kMaxYaw);
    v.optInteger("b", "blend_frames", m.blend_frames, 0, 255);
}

FEINT_FIELDS(AvatarSpawned) {
    v.integer("a", "avatar", m.avatar, 0, kMaxId16);
    v.fixed("hp", "health", m.health, kHealth, 0, kMaxHealthTenths);
    v.optInteger("pl", "pilot", m.pilot, 1, kMaxId16);
}

FEINT_FIELDS(RocketLaunched) {
    v.integer("r", "rocket", m.rocket, 0, kMaxU32);
    v.integer("pl", "shooter", m.shooter, 0, kMaxId16);
    v.template fixedVec<3>("p", "position_m", m.position_m, kMetres, -kMaxMillimetres,
                           kMaxMillimetres);
    v.template fixedVec<3>("v", "velocity_mps", m.velocity_mps, kMetres, -kMaxSpeedMmps,
                           kMaxSpeedMmps);
    v.integer("life", "life_ms", m.life_ms, 0, kMaxOffsetMs);
}

FEINT_FIELDS(RocketEnded) {
    v.integer("r", "rocket", m.rocket, 0, kMaxU32);
    v.enumeration("how", "outcome", m.outcome, kRocketOutcomeNames);
    v.template fixedVec<3>("p", "position_m", m.position_m, kMetres, -kMaxMillimetres,
                           kMaxMillimetres);
    v.optInteger("a", "avatar", m.avatar, 0, kMaxId16);
    v.optNameIndex("part", "part", m.part, kPartNames);
    v.optFixed("dmg", "damage", m.damage, kHealth, 0, kMaxHealthTenths);
}

FEINT_FIELDS(HealthChanged) {
    v.integer("a", "avatar", m.avatar, 0, kMaxId16);
    v.fixed("hp", "health", m.health, kHealth, 0, kMaxHealthTenths);
}

FEINT_FIELDS(KnockedOut) {
    v.integer("a", "avatar", m.avatar, 0, kMaxId16);
    v.integer("by", "by", m.by, 0, kMaxId16);
}

FEINT_FIELDS(PlayerScore) {
    v.integer("pl", "player", m.player, 1, kMaxId16);
    v.integer("shots", "shots", m.shots, 0, kMaxU32);
    v.integer("hits", "hits", m.hits, 0, kMaxU32);
    v.integer("ko", "knockouts", m.knockouts, 0, kMaxU32);
}

FEINT_FIELDS(PlayerJoined) {
    v.integer("pl", "player", m.player, 1, kMaxId16);
    v.enumeration("role", "role", m.role, kRoleNames);
    v.string("name", "name", m.name, kNameRule);
}

FEINT_FIELDS(Events) {
    v.integer("t", "time_ms", m.time_ms, 0, kMaxU32);
    v.structList("join", "joined", m.joined, kMaxEventPlayers, false);
    v.structList("spawn", "spawned", m.spawned, kMaxEventList, false);
    v.structList("seg", "segments", m.segments, kMaxEventList, true);
    v.structList("launch", "launched", m.launched, kMaxEventList, false);
    v.structList("end", "ended", m.ended, kMaxEventList, false);
    v.structList("hp", "health", m.health, kMaxEventList, false);
    v.structList("ko", "knockouts", m.knockouts, kMaxEventList, false);
    v.structList("score", "scores", m.scores, kMaxEventPlayers, false);
    v.intList("rm", "removed", m.removed, 0, kMaxId16, kMaxEventList);
    v.intList("far", "far", m.far, 0, kMaxId16, kMaxEventList);
    v.intList("left", "left", m.left, 1, kMaxId16, kMaxEventPlayers);
    v.optInteger("rnd", "round", m.round, 1, kMaxU32);
    v.optInteger("rend", "round_end_ms", m.round_end_ms, 0, kMaxU32);
}

FEINT_FIELDS(Keyframe) {
    v.integer("t", "time_ms", m.time_ms, 0, kMaxU32);
    v.structList("avatars", "avatars", m.avatars, kMaxKeyframeAvatars, false);
    v.structList("seg", "segments", m.segments, kMaxKeyframeSegments, true);
    v.structList("rockets", "rockets", m.rockets, kMaxKeyframeRockets, false);
    v.structList("players", "players", m.players, kMaxKeyframePlayers, false);
    v.structList("scores", "scores", m.scores, kMaxKeyframePlayers, false);
    v.optInteger("rnd", "round", m.round, 1, kMaxU32);
    v.optInteger("rend", "round_end_ms", m.round_end_ms, 0, kMaxU32);
    v.optInteger("part", "part", m.part, 0, 65534);
    v.optInteger("parts", "parts", m.parts, 2, 65535);
}

FEINT_FIELDS(ErrorMessage) {
    v.string("code", "code", m.code, kCodeRule);
    v.string("msg", "message", m.message, kMessageRule);
    v.string("field", "field", m.field, kPointerRule);
    v.intList("versions", "supported_versions", m.supported_versions, 1, 65535, 16);
}

// A tuple on the wire: [parent, c, x, z, dt, pri, dead].
FEINT_FIELDS(TreeNode) {
    v.integer("parent", "parent", m.parent, -1, 511);
    v.integer("c", "clip", m.clip, 0, 65535);
    v.fixed("x", "x_m", m.position_m.x, kMetres, -kMaxMillimetres, kMaxMillimetres);
    v.fixed("z", "z_m", m.position_m.y, kMetres, -kMaxMillimetres, kMaxMillimetres);
    v.integer("dt", "start_offset_ms", m.start_offset_ms, -kMaxOffsetMs, kMaxOffsetMs);
    v.fixed("pri", "priority", m.priority, kPriority, -kMaxPriority, kMaxPriority);
    v.flag("dead", "dead", m.dead);
}

FEINT_FIELDS(TreeDebug) {
    v.integer("t", "time_ms", m.time_ms, 0, kMaxU32);
    v.integer("a", "avatar", m.avatar, 0, kMaxId16);
    v.integer("total", "total_nodes", m.total_nodes, 0, 100000000);
    v.structList("n", "nodes", m.nodes, 512, true);
    v.intList("best", "best_path", m.best_path, 0, 511, 512);
    v.optInteger("rem", "last_remaining", m.last_remaining, 0, 100000000);
    v.optInteger("del", "last_deleted", m.last_deleted, 0, 100000000);
    v.optInteger("exp", "last_expansions", m.last_expansions, 0, kMaxU32);
    v.optInteger("grow", "expansions_since_commit", m.expansions_since_commit, 0, kMaxU32);
    v.optInteger("bud", "budget_nodes", m.budget_nodes, 0, kMaxU32);
}

FEINT_FIELDS(OperatorResult) {
    v.string("op", "op", m.op, kCodeRule);
    v.string("room", "room", m.room, kRoomRule);
    v.intList("a", "avatars", m.avatars, 0, kMaxId16, 1024);
}

FEINT_FIELDS(FireResult) {
    v.integer("seq", "seq", m.seq, 0, kMaxU32);
    v.flag("ok", "accepted", m.accepted);
    v.optInteger("r", "rocket", m.rocket, 0, kMaxU32);
    v.optString("why", "reason", m.reason, kCodeRule);
}

#undef FEINT_FIELDS

}  // namespace feint::protocol::detail
