// libFuzzer target: a Room (server/net) driven headless by a sequence of client messages from
// several sessions, operator messages included, with ticks between them. The input is lines:
//   <s><json>   session s (1-4) sends a client message (a hello joins the room with its role;
//               the server's token check is assumed passed, as for an operator it admitted)
//   t<n>        the room ticks n + 1 times (n a digit)
//   x<s>        session s leaves;  r<s>  session s is sent a keyframe (a resync)
// Messages that do not decode are dropped, as the server drops them. Every frame the room hands
// over must decode as a server message (text) or, binary, as a pose snapshot or a continuation
// frame (protocol 3); a crash, a sanitizer report or a leak is a finding too.
#include "FuzzCheck.h"
#include "TestPaths.h"

#include "motion/MotionLibraryFile.h"
#include "net/Room.h"
#include "protocol/ContinuationCodec.h"
#include "protocol/JsonCodec.h"
#include "protocol/PoseCodec.h"
#include "protocol/PoseStreamCodec.h"
#include "protocol/RocketCodec.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace {

using namespace feint;

constexpr int kMaxLines = 64;
constexpr int kMaxTicks = 240;

/// Loaded once: the data every room of every input shares.
struct Fixture {
    motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    motion::MotionGraph graph{library, motion::MotionGraphSettings{}};
    world::ClipVolumes volumes{graph.pieces()};
    world::Scene scene =
        world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/open_field.json");
    sim::RoomScenario scenario = [] {
        sim::RoomScenario s = sim::RoomScenario::load(std::string(FEINT_SCENARIOS_DIR) +
                                                      "/rooms/open_field_dodge.json");
        // Small and deterministic: a fixed node budget, planned on the calling thread.
        s.simulation.planner_threads = 0;
        s.simulation.budget.nodes_per_tick = 8;
        s.simulation.budget.total_nodes_per_tick = 0;
        s.simulation.budget.nodes_per_second = 0.0;
        s.simulation.budget.wall_clock_s = 0.0;
        s.simulation.budget.adaptive = false;
        return s;
    }();
};

/// Protocol 7's predicted pose frames, by session: each must follow the one before (the room
/// hands every frame over here, none is skipped).
using PoseDecoders = std::map<std::uint64_t, protocol::PoseStreamDecoder>;

void checkFrames(const std::vector<net::RoomOutput>& outs, PoseDecoders& poses) {
    for (const net::RoomOutput& out : outs) {
        FEINT_FUZZ_CHECK(out.payload != nullptr, "a frame without a payload");
        if (out.binary && protocol::binaryFrameKind(*out.payload) == 2) {
            const auto decoded = protocol::decodeContinuations(*out.payload);
            const auto* error = std::get_if<protocol::ProtocolError>(&decoded);
            FEINT_FUZZ_CHECK(error == nullptr, error->message.c_str());
        } else if (out.binary && protocol::binaryFrameKind(*out.payload) == 3) {
            const auto decoded = protocol::decodeRockets(*out.payload);
            const auto* error = std::get_if<protocol::ProtocolError>(&decoded);
            FEINT_FUZZ_CHECK(error == nullptr, error->message.c_str());
        } else if (out.binary && out.payload->size() > 2 &&
                   (*out.payload)[2] == protocol::kPoseStreamFrameVersion) {
            const auto decoded = poses[out.session].decode(*out.payload);
            const auto* error = std::get_if<protocol::ProtocolError>(&decoded);
            FEINT_FUZZ_CHECK(error == nullptr, error->message.c_str());
        } else if (out.binary) {
            const auto decoded = protocol::decodePoseSnapshot(*out.payload);
            const auto* error = std::get_if<protocol::ProtocolError>(&decoded);
            FEINT_FUZZ_CHECK(error == nullptr, error->message.c_str());
        } else {
            const auto decoded = protocol::decodeServerMessage(*out.payload);
            const auto* error = std::get_if<protocol::ProtocolError>(&decoded);
            FEINT_FUZZ_CHECK(
                error == nullptr,
                (error->code + " at " + error->field + ": " + out.payload->substr(0, 400)).c_str());
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Fixture fixture;
    PoseDecoders poses;
    net::Room room("fuzz", fixture.scenario, fixture.scene, fixture.graph, fixture.volumes, 1,
                   nullptr,
                   [&poses](std::vector<net::RoomOutput> outs) { checkFrames(outs, poses); });
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // As the server admits them: one hello per session, nothing from a session that left.
    enum class State { New, Joined, Left };
    State state[5] = {State::New, State::New, State::New, State::New, State::New};
    int lines = 0;
    int ticks = 0;
    std::size_t at = 0;
    while (at < text.size() && lines < kMaxLines && ticks < kMaxTicks) {
        std::size_t end = text.find('\n', at);
        if (end == std::string_view::npos) {
            end = text.size();
        }
        const std::string_view line = text.substr(at, end - at);
        at = end + 1;
        ++lines;
        if (line.size() < 2) {
            continue;
        }
        const char head = line[0];
        const int digit = line[1] >= '0' && line[1] <= '9' ? line[1] - '0' : -1;
        const std::uint64_t session =
            digit >= 1 && digit <= 4 ? static_cast<std::uint64_t>(digit) : 0;
        if (head == 't' && digit >= 0) {
            for (int i = 0; i <= digit && ticks < kMaxTicks; ++i, ++ticks) {
                room.tickOnce();
            }
        } else if ((head == 'x' || head == 'r') && session != 0 &&
                   state[session] == State::Joined) {
            room.post({head == 'x' ? net::RoomInput::Kind::Leave : net::RoomInput::Kind::Resync,
                       session,
                       {}});
            if (head == 'x') {
                state[session] = State::Left;
            }
        } else if (head >= '1' && head <= '4' && state[head - '0'] != State::Left) {
            const auto decoded = protocol::decodeClientMessage(line.substr(1));
            const auto* message = std::get_if<protocol::ClientMessage>(&decoded);
            if (message == nullptr || std::holds_alternative<protocol::Ping>(*message) ||
                std::holds_alternative<protocol::CreateRoom>(*message)) {
                continue;  // refused by the server, or answered by it without the room
            }
            const bool hello = std::holds_alternative<protocol::Hello>(*message);
            State& own = state[head - '0'];
            if (hello == (own == State::Joined)) {
                continue;  // a second hello, or a message before the first: refused
            }
            own = State::Joined;
            room.post({hello ? net::RoomInput::Kind::Join : net::RoomInput::Kind::Message,
                       static_cast<std::uint64_t>(head - '0'), *message});
        }
    }
    room.tickOnce();
    return 0;
}
