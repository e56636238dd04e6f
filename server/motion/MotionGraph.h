#pragma once

#include "motion/MotionLibrary.h"

#include <memory>
#include <string>
#include <vector>

namespace feint::motion {

/// Which transitions the avatars may take.
enum class MotionGraphKind {
    /// The thesis' graph (Figure 6.1): a clip is left only at its end, into its `next`.
    Thesis,
    /// Exits inside clips as well: every clip is cut at frames at most `exit_spacing_frames`
    /// apart, and at each cut the avatar may go on with the clip or blend into any clip whose
    /// frames there are close enough by the pose distance (Kovar, Gleicher and Pighin 2002).
    Exits,
    /// The thesis' graph, and beside each walking clip its variants with bounded warps
    /// (motion/ClipWarp: stride, drift, turn) wherever the clip may be played: a clip's
    /// successors are its own `next` (core) and then their variants.
    Warps,
};

/// Parses "thesis", "exits" or "warps"; throws std::invalid_argument naming the value otherwise.
MotionGraphKind parseMotionGraphKind(const std::string& name);
const char* motionGraphKindName(MotionGraphKind kind);

struct MotionGraphSettings {
    MotionGraphKind kind = MotionGraphKind::Exits;
    /// Largest distance between two exits of a clip (frames; 6 is 0.2 s at 30 fps).
    int exit_spacing_frames = 6;
    /// A transition from frame x of clip A into frame y of clip B is allowed when, over the
    /// blend window (the n frames from x and from y, each expressed in the ground frame of its
    /// first frame, which the blend aligns), no joint of the 16 parts is further than this
    /// from its counterpart (metres). The blend spreads that gap over n frames. See
    /// server/motion/README.md, "The motion graph", for the choice.
    float max_joint_gap_m = 0.12f;
};

/// Where a piece of the graph comes from: frames [first_frame, exit_frame + n) of a source
/// clip, whose successors start at its frame exit_frame.
struct PieceSource {
    int clip = 0;
    int first_frame = 0;
    int exit_frame = 0;
    int warp = -1;  ///< a warps graph's variant: index into standardWarps(); -1: as recorded
};

/// One transition of the graph that is not a clip going on: from frame `from_frame` of a
/// source clip into frame `to_frame` of another, with the gaps the blend must close.
struct GraphTransition {
    int from_clip = 0;
    int from_frame = 0;
    int to_clip = 0;
    int to_frame = 0;
    bool authored = false;      ///< one of the source library's own (a clip's `next`)
    float joint_gap_m = 0.0f;   ///< largest joint distance over the blend window (metres)
    float root_gap_m = 0.0f;    ///< root distance at the window's first frame (metres)
    float turn_gap_deg = 0.0f;  ///< root heading difference there (degrees, absolute)
};

/// The motion graph the avatars play: a library whose clips are *pieces* of the source
/// library's clips, cut at the exits. Each piece's `next` lists the piece that goes on with
/// the same clip (first) and the pieces the transitions at its exit lead into, so the
/// planner, the world and every client play pieces exactly as they play clips: a piece ends
/// where its successors start, blended over n frames as always, and going on with a clip
/// blends identical frames. With the thesis' kind the pieces are the source clips themselves.
///
/// A piece's preference is its clip's mu raised to the piece's share of the clip's advance,
/// so a clip played through costs its path what the whole clip did.
///
/// Knockout clips (Clip::knockout) are cut into pieces like any clip and keep their own
/// `next`, but no transition is found into or out of them and a warps graph does not warp
/// them: only the server starts one (at firstPiece), and the planner never reaches it.
class MotionGraph {
  public:
    /// Builds the graph; deterministic (the same library and settings give the same pieces).
    /// Throws MotionLibraryError if the settings are out of range.
    MotionGraph(const MotionLibrary& source, const MotionGraphSettings& settings);

    const MotionGraphSettings& settings() const { return m_settings; }
    const MotionLibrary& source() const { return *m_source; }
    /// The pieces as a library (ids 1..P); what the planner, the world and clients play.
    const MotionLibrary& pieces() const { return *m_library; }
    /// The source clip and frames of a piece.
    const PieceSource& piece(int id) const { return m_pieces[static_cast<std::size_t>(id - 1)]; }
    /// The piece that starts a source clip at its frame 0.
    int firstPiece(int source_clip) const {
        return m_first_piece[static_cast<std::size_t>(source_clip - 1)];
    }
    /// Whether `next` goes on with the clip of `piece` (no transition: the same clip plays on).
    bool continues(int piece, int next) const;
    /// How many of a piece's successors (the first ones of its `next`) are the clip going on
    /// and the source library's own transitions; the others are transitions found inside clips.
    int coreSuccessors(int id) const { return m_core[static_cast<std::size_t>(id - 1)]; }
    /// Every transition between clips (going on with a clip is none), the authored first.
    const std::vector<GraphTransition>& transitions() const { return m_transitions; }
    /// The exits of a source clip: the frames at which its successors may start.
    std::vector<int> exits(int source_clip) const;
    /// The library's document (motionLibraryToJson), as clients receive it.
    std::string document() const;

  private:
    /// Appends the warped variants of every warpable clip (a warps graph) and gives every
    /// clip its successors and their variants.
    void addWarps(std::vector<Clip>& clips);

    MotionGraphSettings m_settings;
    std::shared_ptr<const MotionLibrary> m_source;
    std::shared_ptr<const MotionLibrary> m_library;
    std::vector<PieceSource> m_pieces;
    std::vector<int> m_first_piece;
    std::vector<int> m_core;
    std::vector<GraphTransition> m_transitions;
};

}  // namespace feint::motion
