#include "DefaultLibraryFixture.h"

#include "motion/ForwardKinematics.h"
#include "motion/MotionGraph.h"
#include "motion/PlacedPose.h"
#include "motion/SegmentPlayback.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

namespace {

const MotionGraph& exitsGraph() {
    static const MotionGraph graph(defaultLibrary(), MotionGraphSettings{});
    return graph;
}

/// The largest distance between the joints of two world poses (metres).
float jointGap(const Pose& a, const Pose& b) {
    const PartTransforms ta = forwardKinematics(Skeleton::standard(), a);
    const PartTransforms tb = forwardKinematics(Skeleton::standard(), b);
    float gap = 0.0f;
    for (std::size_t p = 0; p < kBodyPartCount; ++p) {
        gap = std::max(gap, glm::distance(ta[p].position, tb[p].position));
    }
    return gap;
}

}  // namespace

TEST_CASE("MotionGraph: the thesis' graph is the library itself") {
    const MotionLibrary& lib = defaultLibrary();
    const MotionGraph graph(lib, MotionGraphSettings{MotionGraphKind::Thesis});
    REQUIRE(graph.pieces().clips().size() == lib.clips().size());
    for (const Clip& clip : lib.clips()) {
        const Clip& piece = graph.pieces().clip(clip.id);
        CHECK(piece.next == clip.next);
        CHECK(piece.preference == clip.preference);
        CHECK(piece.frameCount() == clip.frameCount());
        CHECK(graph.firstPiece(clip.id) == clip.id);
        CHECK(graph.piece(clip.id).exit_frame == lib.advanceFrames(clip.id));
        CHECK(graph.coreSuccessors(clip.id) == static_cast<int>(clip.next.size()));
        for (int n : clip.next) {
            CHECK_FALSE(graph.continues(clip.id, n));
        }
    }
    CHECK(std::all_of(graph.transitions().begin(), graph.transitions().end(),
                      [](const GraphTransition& t) { return t.authored; }));
}

TEST_CASE(
    "MotionGraph: every clip has exits at most the spacing apart, and keeps its own "
    "transitions at its end") {
    const MotionLibrary& lib = defaultLibrary();
    const MotionGraph& graph = exitsGraph();
    const int spacing = graph.settings().exit_spacing_frames;
    for (const Clip& clip : lib.clips()) {
        const std::vector<int> exits = graph.exits(clip.id);
        REQUIRE(!exits.empty());
        CHECK(exits.back() == lib.advanceFrames(clip.id));
        CHECK(exits.front() <= spacing);
        for (std::size_t i = 1; i < exits.size(); ++i) {
            CHECK(exits[i] - exits[i - 1] <= spacing);
        }
        // Played through, the clip ends in the last of its pieces from frame 0; that piece
        // leads to the first piece of each of the clip's own successors.
        int p = graph.firstPiece(clip.id);
        while (graph.pieces().clip(p).goes_on != 0) {
            p = graph.pieces().clip(p).goes_on;
        }
        CHECK(graph.piece(p).exit_frame == lib.advanceFrames(clip.id));
        const std::vector<int>& next = graph.pieces().clip(p).next;
        for (int n : clip.next) {
            CHECK(std::find(next.begin(), next.end(), graph.firstPiece(n)) != next.end());
        }
    }
}

TEST_CASE("MotionGraph: transitions found inside clips stay within the stated gap") {
    const MotionGraph& graph = exitsGraph();
    int found = 0;
    for (const GraphTransition& t : graph.transitions()) {
        if (t.authored) {
            continue;
        }
        ++found;
        CHECK(t.joint_gap_m <= graph.settings().max_joint_gap_m);
        CHECK(t.from_clip != t.to_clip);
    }
    CHECK(found > 100);
    // A stricter threshold finds fewer; none keeps only the authored ones.
    MotionGraphSettings strict;
    strict.max_joint_gap_m = 0.05f;
    const MotionGraph fewer(defaultLibrary(), strict);
    CHECK(fewer.transitions().size() < graph.transitions().size());
}

TEST_CASE("MotionGraph: a clip played piece by piece is the clip itself") {
    const MotionLibrary& lib = defaultLibrary();
    const MotionGraph& graph = exitsGraph();
    const MotionLibrary& pieces = graph.pieces();
    for (const int clip : {1, 3, 8, 11, 21}) {
        const MotionSegment whole{clip, 0.0, Placement{{1.0f, -2.0f}, 0.7f}};
        std::vector<MotionSegment> played{{graph.firstPiece(clip), 0.0, whole.placement}};
        while (pieces.clip(played.back().clip).goes_on != 0) {
            played.push_back(
                followingSegment(pieces, played.back(), pieces.clip(played.back().clip).goes_on));
        }
        double preference = 1.0;
        for (const MotionSegment& s : played) {
            preference *= pieces.clip(s.clip).preference;
        }
        CHECK(preference == Approx(lib.clip(clip).preference).epsilon(1e-4));
        const double end_s = lib.advanceSeconds(clip);
        for (double t = 0.0; t < end_s; t += 0.5 / lib.fps()) {
            std::size_t cur = 0;
            while (cur + 1 < played.size() && played[cur + 1].start_time_s <= t + 1e-9) {
                ++cur;
            }
            const Pose expected = segmentPose(lib, whole, nullptr, t);
            const Pose got =
                segmentPose(pieces, played[cur], cur > 0 ? &played[cur - 1] : nullptr, t);
            INFO("clip " << clip << " at " << t << " s");
            CHECK(jointGap(expected, got) < 1e-4f);
        }
    }
}

TEST_CASE("MotionGraph: the same library and settings give the same pieces") {
    const MotionGraph again(defaultLibrary(), MotionGraphSettings{});
    CHECK(again.document() == exitsGraph().document());
    CHECK(again.transitions().size() == exitsGraph().transitions().size());
}

TEST_CASE("MotionGraph: settings out of range are refused by name") {
    MotionGraphSettings s;
    s.exit_spacing_frames = 0;
    CHECK_THROWS_WITH(MotionGraph(defaultLibrary(), s), Catch::Contains("exit_spacing_frames"));
    s = MotionGraphSettings{};
    s.max_joint_gap_m = std::nanf("");
    CHECK_THROWS_WITH(MotionGraph(defaultLibrary(), s), Catch::Contains("max_joint_gap_m"));
    CHECK_THROWS_WITH(parseMotionGraphKind("kovar"), Catch::Contains("kovar"));
}

TEST_CASE("MotionGraph: the warps graph is the thesis' with warped variants beside its walks") {
    const MotionLibrary& lib = defaultLibrary();
    const MotionGraph graph(lib, MotionGraphSettings{MotionGraphKind::Warps});
    const MotionLibrary& played = graph.pieces();
    const int count = static_cast<int>(lib.clips().size());
    REQUIRE(static_cast<int>(played.clips().size()) > count);
    CHECK(parseMotionGraphKind("warps") == MotionGraphKind::Warps);
    CHECK(std::string(motionGraphKindName(MotionGraphKind::Warps)) == "warps");
    for (const Clip& clip : played.clips()) {
        INFO(clip.id << " " << clip.name);
        const PieceSource& from = graph.piece(clip.id);
        const Clip& src = lib.clip(from.clip);
        // The source clips first, as they are; then the variants, each of a warpable clip.
        CHECK((from.warp < 0) == (clip.id <= count));
        CHECK(clip.frameCount() == src.frameCount());
        CHECK(clip.preference == src.preference);
        // Successors: the source's own (the core), then their variants only.
        REQUIRE(graph.coreSuccessors(clip.id) == static_cast<int>(src.next.size()));
        CHECK(std::equal(src.next.begin(), src.next.end(), clip.next.begin()));
        for (std::size_t k = src.next.size(); k < clip.next.size(); ++k) {
            const PieceSource& v = graph.piece(clip.next[k]);
            CHECK(v.warp >= 0);
            CHECK(std::find(src.next.begin(), src.next.end(), v.clip) != src.next.end());
        }
        if (from.warp < 0) {
            CHECK(jointGap(clip.frames.back(), src.frames.back()) < 1e-5f);
        } else {
            CHECK(clip.name.find(src.name + " (") == 0);
            CHECK(jointGap(clip.frames.front(), src.frames.front()) < 1e-4f);
        }
    }
}

TEST_CASE("MotionGraph: no transition leads into or out of a knockout clip, in any graph") {
    const MotionLibrary& lib = defaultLibrary();
    for (MotionGraphKind kind :
         {MotionGraphKind::Thesis, MotionGraphKind::Exits, MotionGraphKind::Warps}) {
        const MotionGraph graph(lib, MotionGraphSettings{kind});
        const MotionLibrary& pieces = graph.pieces();
        INFO(motionGraphKindName(kind));
        int knockout_pieces = 0;
        for (const Clip& piece : pieces.clips()) {
            const PieceSource& from = graph.piece(piece.id);
            INFO(piece.id << " " << piece.name);
            CHECK(piece.knockout == lib.clip(from.clip).knockout);
            knockout_pieces += piece.knockout ? 1 : 0;
            if (piece.knockout) {
                CHECK(from.warp < 0);  // never warped
            }
            // A knockout piece goes on with its clip or into its clip's own `next`; no other
            // piece leads into one.
            for (int n : piece.next) {
                CHECK(pieces.clip(n).knockout == piece.knockout);
                if (piece.knockout && !graph.continues(piece.id, n)) {
                    const std::vector<int>& own = lib.clip(from.clip).next;
                    CHECK(std::find(own.begin(), own.end(), graph.piece(n).clip) != own.end());
                    CHECK(graph.piece(n).first_frame == 0);
                }
            }
        }
        CHECK(knockout_pieces >= 2);
        for (const GraphTransition& t : graph.transitions()) {
            if (lib.clip(t.from_clip).knockout || lib.clip(t.to_clip).knockout) {
                CHECK(t.authored);
                CHECK(lib.clip(t.from_clip).knockout);
                CHECK(lib.clip(t.to_clip).knockout);
            }
        }
    }
    // The exits graph cuts the knockout clips as any other: Collapse played through, piece by
    // piece, ends where Lie's first piece starts.
    const MotionGraph& graph = exitsGraph();
    const int collapse = 23;
    const int lie = 24;
    REQUIRE(lib.clip(collapse).knockout);
    CHECK(graph.exits(collapse).size() > 1);
    CHECK(graph.exits(lie).size() > 1);
    int p = graph.firstPiece(collapse);
    while (graph.pieces().clip(p).goes_on != 0) {
        p = graph.pieces().clip(p).goes_on;
    }
    CHECK(graph.pieces().clip(p).next == std::vector<int>{graph.firstPiece(lie)});
}
