#include "motion/MotionGraph.h"

#include "motion/ClipWarp.h"
#include "motion/ForwardKinematics.h"
#include "motion/MotionLibraryFile.h"
#include "motion/PlacedPose.h"
#include "motion/PoseDistance.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace feint::motion {
namespace {

constexpr float kDegreesPerRadian = 57.29578f;

/// Frames 0 = c_0 < c_1 < ... < c_k = last, evenly spaced at most `spacing` apart.
std::vector<int> evenCuts(int last, int spacing) {
    const int count = std::max(1, (last + spacing - 1) / spacing);
    std::vector<int> cuts;
    for (int i = 0; i <= count; ++i) {
        const int c = static_cast<int>(std::lround(static_cast<double>(i) * last / count));
        if (cuts.empty() || c > cuts.back()) {
            cuts.push_back(c);
        }
    }
    return cuts;
}

}  // namespace

MotionGraphKind parseMotionGraphKind(const std::string& name) {
    if (name == "thesis") {
        return MotionGraphKind::Thesis;
    }
    if (name == "exits") {
        return MotionGraphKind::Exits;
    }
    if (name == "warps") {
        return MotionGraphKind::Warps;
    }
    throw std::invalid_argument("unknown motion graph '" + name + "' (thesis, exits or warps)");
}

const char* motionGraphKindName(MotionGraphKind kind) {
    switch (kind) {
        case MotionGraphKind::Thesis:
            return "thesis";
        case MotionGraphKind::Exits:
            return "exits";
        case MotionGraphKind::Warps:
            return "warps";
    }
    return "thesis";
}

MotionGraph::MotionGraph(const MotionLibrary& source, const MotionGraphSettings& settings)
    : m_settings(settings), m_source(std::make_shared<const MotionLibrary>(source)) {
    if (settings.exit_spacing_frames < 1) {
        throw MotionLibraryError("motion graph: exit_spacing_frames must be 1 or more");
    }
    if (!(settings.max_joint_gap_m >= 0.0f) || !std::isfinite(settings.max_joint_gap_m)) {
        throw MotionLibraryError("motion graph: max_joint_gap_m must be a number of 0 or more");
    }
    const MotionLibrary& lib = *m_source;
    const int n = lib.blendFrames();
    const int count = static_cast<int>(lib.clips().size());
    const bool exits = settings.kind == MotionGraphKind::Exits;

    // The cuts of every clip: where pieces start and end.
    std::vector<std::vector<int>> cuts(static_cast<std::size_t>(count));
    std::vector<ClipJoints> joints;
    for (int c = 1; c <= count; ++c) {
        const int last = lib.advanceFrames(c);
        cuts[static_cast<std::size_t>(c - 1)] =
            exits ? evenCuts(last, settings.exit_spacing_frames) : std::vector<int>{0, last};
        joints.push_back(clipJoints(lib.clip(c), lib.skeleton()));
    }
    // Pieces, clip by clip: from each cut to the next.
    for (int c = 1; c <= count; ++c) {
        const std::vector<int>& cc = cuts[static_cast<std::size_t>(c - 1)];
        m_first_piece.push_back(static_cast<int>(m_pieces.size()) + 1);
        for (std::size_t i = 0; i + 1 < cc.size(); ++i) {
            m_pieces.push_back({c, cc[i], cc[i + 1]});
        }
    }
    // A piece entering a clip at any frame: up to the first cut at least half the spacing on
    // (made when first used), so that no piece is much shorter than the others.
    const int min_piece = std::max(1, settings.exit_spacing_frames / 2);
    std::map<std::pair<int, int>, int> entry_piece;
    for (int p = 0; p < static_cast<int>(m_pieces.size()); ++p) {
        entry_piece[{m_pieces[static_cast<std::size_t>(p)].clip,
                     m_pieces[static_cast<std::size_t>(p)].first_frame}] = p + 1;
    }
    const auto pieceEntering = [&](int clip, int frame) {
        const auto it = entry_piece.find({clip, frame});
        if (it != entry_piece.end()) {
            return it->second;
        }
        const std::vector<int>& cc = cuts[static_cast<std::size_t>(clip - 1)];
        const int exit = *std::lower_bound(cc.begin(), cc.end(), frame + min_piece);
        m_pieces.push_back({clip, frame, exit});
        const int id = static_cast<int>(m_pieces.size());
        entry_piece[{clip, frame}] = id;
        return id;
    };
    const auto gapOf = [&](int a, int x, int b, int y) {
        return windowGap(lib.clip(a), joints[static_cast<std::size_t>(a - 1)], x, lib.clip(b),
                         joints[static_cast<std::size_t>(b - 1)], y, n);
    };
    // Transitions at each exit (clip, cut): the authored ones at each clip's end, then (exits)
    // at every cut into the closest frame of each other clip, when close enough.
    std::map<std::pair<int, int>, std::vector<int>> exit_next;
    for (int a = 1; a <= count; ++a) {
        const int x = cuts[static_cast<std::size_t>(a - 1)].back();
        for (int b : lib.clip(a).next) {
            const WindowGap g = gapOf(a, x, b, 0);
            m_transitions.push_back({a, x, b, 0, true, g.joint_m, g.root_m, g.turn_deg});
            exit_next[{a, x}].push_back(m_first_piece[static_cast<std::size_t>(b - 1)]);
        }
    }
    // None into or out of a knockout clip: only the server starts one, and it plays on into
    // its own `next` (its pieces go on with each other as any clip's do).
    if (exits) {
        for (int a = 1; a <= count; ++a) {
            if (lib.clip(a).knockout) {
                continue;
            }
            const std::vector<int>& ca = cuts[static_cast<std::size_t>(a - 1)];
            for (std::size_t i = 1; i < ca.size(); ++i) {
                const int x = ca[i];
                std::vector<int>& next = exit_next[{a, x}];
                for (int b = 1; b <= count; ++b) {
                    if (b == a || lib.clip(b).knockout) {
                        continue;
                    }
                    int best_y = -1;
                    WindowGap best;
                    for (int y = 0; y + min_piece <= lib.advanceFrames(b); ++y) {
                        const WindowGap g = gapOf(a, x, b, y);
                        if (best_y < 0 || g.joint_m < best.joint_m) {
                            best = g;
                            best_y = y;
                        }
                    }
                    if (best_y < 0 || best.joint_m > settings.max_joint_gap_m) {
                        continue;
                    }
                    const int target = pieceEntering(b, best_y);
                    if (std::find(next.begin(), next.end(), target) != next.end()) {
                        continue;  // authored already
                    }
                    next.push_back(target);
                    m_transitions.push_back(
                        {a, x, b, best_y, false, best.joint_m, best.root_m, best.turn_deg});
                }
            }
        }
    }
    // The pieces as clips.
    std::vector<Clip> clips;
    for (std::size_t p = 0; p < m_pieces.size(); ++p) {
        const PieceSource& s = m_pieces[p];
        const Clip& src = lib.clip(s.clip);
        Clip piece;
        piece.id = static_cast<int>(p) + 1;
        piece.name = exits ? src.name + " [" + std::to_string(s.first_frame) + "-" +
                                 std::to_string(s.exit_frame) + "]"
                           : src.name;
        const bool last = s.exit_frame == lib.advanceFrames(s.clip);
        if (!last) {
            piece.goes_on = entry_piece.at({s.clip, s.exit_frame});  // the clip goes on
            piece.next.push_back(piece.goes_on);
        }
        // The authored transitions come first at a clip's end (made first above).
        m_core.push_back(last ? static_cast<int>(src.next.size()) : 1);
        for (int q : exit_next[{s.clip, s.exit_frame}]) {
            piece.next.push_back(q);
        }
        const float share = static_cast<float>(s.exit_frame - s.first_frame) /
                            static_cast<float>(std::max(1, lib.advanceFrames(s.clip)));
        piece.preference = std::pow(src.preference, share);
        piece.knockout = src.knockout;
        const auto first = src.frames.begin() + s.first_frame;
        piece.frames =
            rebasedFrames(std::vector<Pose>(first, first + (s.exit_frame - s.first_frame + n)));
        clips.push_back(std::move(piece));
    }
    if (settings.kind == MotionGraphKind::Thesis) {
        // The pieces are the clips: play the source itself, numbers and all.
        m_library = m_source;
        return;
    }
    if (settings.kind == MotionGraphKind::Warps) {
        addWarps(clips);
    }
    // Through the document and back, so that the server plays exactly the numbers clients get.
    const MotionLibrary built(lib.fps(), n, std::move(clips));
    const nlohmann::json doc = motionLibraryToJson(built, "motion graph");
    m_library = std::make_shared<const MotionLibrary>(parseMotionLibrary(doc, "motion graph"));
}

void MotionGraph::addWarps(std::vector<Clip>& clips) {
    const MotionLibrary& lib = *m_source;
    const Skeleton& skeleton = lib.skeleton();
    const std::vector<ClipWarp> warps = standardWarps();
    const int count = static_cast<int>(lib.clips().size());
    constexpr float kSameEndM = 0.02f;
    constexpr float kSameEndRad = 2.0f / kDegreesPerRadian;
    std::vector<std::vector<int>> variants(static_cast<std::size_t>(count));
    for (int c = 1; c <= count; ++c) {
        const Clip& src = lib.clip(c);
        const int end = lib.advanceFrames(c);
        if (src.knockout || !warpable(src, skeleton, end)) {
            continue;  // a knockout clip plays as recorded
        }
        for (std::size_t w = 0; w < warps.size(); ++w) {
            Clip v;
            v.frames = warpedFrames(src, skeleton, warps[w], end);
            // A warp that barely moves where the clip ends (a stride scaled on a turn in
            // place) adds nothing but branches.
            const Placement a = groundOf(src.frames[static_cast<std::size_t>(end)]);
            const Placement b = groundOf(v.frames[static_cast<std::size_t>(end)]);
            if (glm::distance(a.position, b.position) < kSameEndM &&
                std::fabs(wrapAngle(b.yaw - a.yaw)) < kSameEndRad) {
                continue;
            }
            v.id = static_cast<int>(clips.size()) + 1;
            v.name = src.name + " (" + warps[w].describe() + ")";
            v.preference = src.preference;
            variants[static_cast<std::size_t>(c - 1)].push_back(v.id);
            m_pieces.push_back({c, 0, end, static_cast<int>(w)});
            m_core.push_back(static_cast<int>(src.next.size()));
            clips.push_back(std::move(v));
        }
    }
    // Every clip, as recorded or warped, goes on into its source's own successors and then
    // into their variants.
    for (Clip& clip : clips) {
        const Clip& src = lib.clip(m_pieces[static_cast<std::size_t>(clip.id - 1)].clip);
        clip.next = src.next;
        for (int b : src.next) {
            for (int v : variants[static_cast<std::size_t>(b - 1)]) {
                clip.next.push_back(v);
            }
        }
    }
}

std::string MotionGraph::document() const {
    return motionLibraryToJson(*m_library, std::string("motion graph '") +
                                               motionGraphKindName(m_settings.kind) +
                                               "' of the library")
        .dump();
}

bool MotionGraph::continues(int piece, int next) const {
    const PieceSource& a = this->piece(piece);
    const PieceSource& b = this->piece(next);
    return a.clip == b.clip && b.first_frame == a.exit_frame;
}

std::vector<int> MotionGraph::exits(int source_clip) const {
    std::vector<int> out;
    for (const PieceSource& p : m_pieces) {
        if (p.clip == source_clip && std::find(out.begin(), out.end(), p.exit_frame) == out.end()) {
            out.push_back(p.exit_frame);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace feint::motion
