#pragma once

#include "bot/AvatarMirror.h"
#include "bot/BotMode.h"
#include "bot/BotSettings.h"
#include "bot/ClockSync.h"
#include "bot/ConnectionStats.h"
#include "bot/PilotRoute.h"
#include "bot/RandomRocketModel.h"
#include "bot/SharedData.h"
#include "bot/WsClient.h"
#include "protocol/ClientMessages.h"
#include "protocol/PoseStreamCodec.h"
#include "protocol/ServerMessages.h"

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>

namespace feint::bot {

/// One WebSocket connection of the bot and the mode it plays (fire, aim, pilot or watch). Lives
/// on the io thread: the runner calls tick() every few milliseconds with the client clock;
/// network handlers only record what arrived. A well-behaved client: it paces its messages
/// under the server's limits, reconnects with exponential backoff when the server asks it to
/// (close 1001, 1012, 1013) or the connection drops, and closes with 1000 when it is done.
class BotConnection {
  public:
    /// A fatal condition (e.g. the motion library cannot be loaded): the run stops.
    using Fatal = std::function<void(const std::string&)>;

    /// A connection numbered `index`, playing `mode`, seeded with `seed`.
    /// `epoch` is the client clock's zero (the runner's start).
    BotConnection(WsClient& client, SharedData& shared, const BotSettings& settings, int index,
                  BotMode mode, std::uint32_t seed, std::chrono::steady_clock::time_point epoch,
                  Fatal fatal);
    BotConnection(const BotConnection&) = delete;
    BotConnection& operator=(const BotConnection&) = delete;

    /// Opens the connection (the first time, or again after a backoff).
    void start(double now_ms);
    /// Acts: pings, fires, steers, reconnects; `now_ms` is the client clock (milliseconds).
    void tick(double now_ms);
    /// Stops acting; waits for own rockets' outcomes (at most `deadline_ms`), then closes.
    void beginDrain(double now_ms, double deadline_ms);
    /// Closes now, whatever is outstanding.
    void abort();
    /// Closed (or never connected) and not coming back.
    bool done() const { return m_state == State::Done; }
    /// Joined a room (welcome and keyframe received) at least once.
    bool everJoined() const { return m_stats.connects > 0; }
    /// Counts so far; final once done() (call finish() first).
    const ConnectionStats& stats() const { return m_stats; }
    /// Books what is still outstanding as lost; call once at the end.
    void finish(double now_ms);
    /// The mode it plays.
    BotMode mode() const { return m_mode; }

  private:
    enum class State { Idle, Connecting, Open, Joined, Closing, Done };
    struct Outstanding {
        double deadline_ms = 0.0;  ///< server time: no outcome heard by then is a lost one
        bool launched = false;
        double sent_ms = 0.0;  ///< this bot's clock when its fire was sent
    };

    void onOpen();
    void onClose(bool failed);
    void onMessage(WsClient::message_ptr message);
    void handle(const protocol::ServerMessage& message);
    void onWelcome(const protocol::Welcome& welcome);
    void onKeyframe(const protocol::Keyframe& keyframe);
    void onEvents(const protocol::Events& events);
    void onFireResult(const protocol::FireResult& result);
    void onPoses(const std::string& payload);
    /// A tick's continuations (protocol 3), into the mirror.
    void onContinuations(const std::string& payload);
    /// A rocket frame (protocol 5): its launches, ends and health applied as events are.
    void onRockets(const std::string& payload);
    /// A frame of the room's stream (events or continuations) of server time `time_ms`: its
    /// gap and delay from the one before.
    void streamFrame(std::int64_t time_ms);
    void send(const protocol::ClientMessage& message);
    void sendFlood();
    void closeNow(std::uint16_t code, const std::string& reason);
    double serverNowS() const;
    double clockMs() const;

    void fireTick();
    void aimTick();
    void pilotTick();
    void sendFire(const glm::vec3& origin, float yaw, float pitch, bool with_camera);
    double rocketSpeed();
    bool mayFire() const;
    std::optional<protocol::AvatarId> nextTarget();

    WsClient& m_client;
    SharedData& m_shared;
    const BotSettings& m_settings;
    int m_index;
    BotMode m_mode;
    std::chrono::steady_clock::time_point m_epoch;
    Fatal m_fatal;
    std::mt19937 m_rng;
    RandomRocketModel m_model;
    PilotRoute m_route;

    State m_state = State::Idle;
    websocketpp::connection_hdl m_hdl;
    double m_now_ms = 0.0;
    double m_open_since_ms = 0.0;
    double m_reconnect_at_ms = 1e300;  // Idle before start(): the runner starts it
    int m_backoff_step = 0;
    bool m_draining = false;
    double m_drain_deadline_ms = 0.0;
    bool m_we_closed = false;

    std::optional<protocol::Welcome> m_welcome;
    const motion::MotionLibrary* m_library = nullptr;
    const SceneObstacles* m_scene = nullptr;
    AvatarMirror m_mirror;
    protocol::PoseStreamDecoder m_poses;              // protocol 7's predicted pose frames
    int m_keyframe_next_part = 0;                     // of a split keyframe: the part expected next
    std::set<protocol::RocketId> m_keyframe_rockets;  // live rockets of the keyframe's parts
    ClockSync m_clock;
    std::map<std::uint32_t, double> m_pings;  // id -> sent (client ms)
    std::uint32_t m_next_ping = 1;
    double m_next_ping_ms = 0.0;
    double m_next_forget_ms = 0.0;  ///< when the mirror next drops what has played
    std::uint32_t m_seq = 0;
    double m_last_events_ms = -1.0;

    // shooting
    std::deque<std::uint32_t> m_pending_acks;  // fire seqs, in order
    std::deque<double> m_pending_sent_ms;      // when each was sent (this bot's clock)
    std::map<protocol::RocketId, Outstanding> m_outstanding;
    std::set<protocol::RocketId> m_ended;
    /// Own launches seen before their ack, with when their events came (this bot's clock).
    std::map<protocol::RocketId, double> m_launched_early;
    double m_last_launch_t_ms = -1e30;    // server time of the last own launch event
    double m_last_stream_ms = -1.0;       // when the last stream frame came (local ms)
    std::int64_t m_last_stream_t_ms = 0;  // and its server time
    double m_latest_t_ms = -1e30;  // server time of the latest events, continuations or keyframe
    std::size_t m_round_robin = 0;
    std::optional<protocol::AvatarId> m_aim_target;
    std::optional<glm::vec3> m_aim_spot;
    float m_view_yaw = 0.0f;
    float m_view_pitch = 0.0f;
    double m_next_cam_ms = 0.0;

    // pilot
    std::size_t m_leg = 0;
    double m_leg_end_ms = 0.0;
    protocol::Command m_command = protocol::Command::None;
    double m_next_cmd_ms = 0.0;
    bool m_in_collision = false;

    ConnectionStats m_stats;
};

}  // namespace feint::bot
