#pragma once

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>

namespace feint::planner {

/// How frontier nodes are ordered for expansion.
enum class Strategy {
    GoalAging,      ///< command Type1: M_path * M_aging (eq. 7.6)
    GoalOnly,       ///< command Type2 / dodge Type2: M_path (* M_blood when dodging)
    BreadthFirst,   ///< command Type3 / dodge Type4: shallowest first, oldest first
    GoalDepth,      ///< dodge Type1: M_path * M_depth * M_blood (eq. 7.14)
    GoalDepthAging  ///< dodge Type3: M_path * M_aging * M_blood (aging instead of depth)
};

/// How the root child to commit is chosen.
enum class Analysis {
    BestPath,     ///< Figure 6.6 (commands); leaf health, then minimum avoid rate (dodging)
    BestSubtree,  ///< mean leaf health, then mean avoid rate of all nodes
    RootChildren  ///< greedy: look only at the root's children
};

/// Parameters of the planner, with the defaults Feint uses (documented in
/// server/planner/README.md).
struct PlannerSettings {
    Strategy command_strategy = Strategy::GoalAging;
    Strategy dodge_strategy = Strategy::GoalDepth;
    Analysis analysis = Analysis::BestPath;
    int max_depth = 0;          ///< 0: unlimited; n: nodes at depth n are not expanded
    int node_capacity = 16384;  ///< nodes per avatar's pool
    /// Nodes starting this long after the root (seconds) are not expanded: the planning
    /// horizon; 0 for none. Without it a chain of preference-1 clips (walking on and on, whose
    /// M_path never decays) runs ahead hundreds of clips under M_depth and fills the pool.
    float horizon_s = 4.0f;
    /// The planning horizon (seconds) while following a command (no threat); 0 for none. It is
    /// 1 / command_mu_aging, where M_aging (eq. 7.5) reaches 0 and a node adds nothing to a
    /// path. A corner of the maze needs a stop, a quarter turn and a new start (about 4 s)
    /// before the avatar makes way in the new direction, so with 4 s the tree cannot tell a turn
    /// into the side corridor from walking on past it; with 8 s the maze route reaches its goal
    /// and scene B's drum is crossed. A pilot's reversal needs no shorter horizon since
    /// M_position is the way a node makes (positionMatch), counted once per node. A tree with
    /// neither a command nor a threat (an idle avatar) plans to horizon_s with mu_aging.
    float command_horizon_s = 8.0f;
    /// With a motion graph of exits inside clips (PlannerContext::graph): a node starting this
    /// many seconds or more after the root takes only its clip going on and the clips' own
    /// transitions (the thesis' graph); those found inside clips branch the tree nearer the
    /// root, where they make the avatar quick to answer. Five exits a second, each with
    /// several transitions, would otherwise spread a small budget too thin to see far ahead.
    float exits_horizon_s = 1.0f;
    /// A factor on mu_motion of a node reached by a transition found inside a clip: each such
    /// transition costs a path as a less preferred clip would, so the avatar leaves a clip early
    /// where that gains something (a rocket dodged, a command answered), not for nothing.
    float found_transition_preference = 0.9f;
    /// With a warps graph, the depth down to which a node may play a warped variant of a clip
    /// (1: the root's children only). Deeper nodes play the clips as recorded: the tree tries
    /// the small changes where they place the avatar for what it meets next, and still sees as
    /// far ahead as the thesis' graph. A variant costs found_transition_preference too.
    int warp_depth = 2;
    /// Warps are tried only by a tree that gets at least this many expansions a second on
    /// average (Simulation): each expansion near the root makes seven times the children, which
    /// a starved crowd cannot afford and from which it would gain nothing.
    float warp_min_expansions_per_s = 300.0f;
    /// A factor on mu_motion of both clips of a loop the avatar is caught in under one command
    /// (MotionTree::breakLoop), until the command changes.
    float loop_preference = 0.5f;
    /// The other avatars are obstacles (PlannerContext::world): a node whose part boxes overlap
    /// a neighbour's, as the neighbour's committed motion places them at each frame's time
    /// (past its queue, its last clip played on), collides. Only frames within
    /// avoid_avatars_horizon_s of now are checked: further ahead a neighbour's motion is a guess.
    bool avoid_avatars = false;
    float avoid_avatars_horizon_s = 2.0f;
    /// Who yields to whom: an avatar yields to those of a lower handle index. It takes their
    /// last clip as played on past their queue (the way they are going), and those that yield
    /// to it as holding their last committed pose there. Off: every neighbour played on.
    bool avoid_avatars_by_priority = true;
    /// Reservations (world::AvatarForecast): past a neighbour's committed motion, it stops the
    /// quickest way and stands (motion::StopPaths), and a tree commits a clip only when the
    /// clip and its own way to rest from there keep clear of every neighbour's reservation
    /// (else it takes the next best, and at last the first clip of its own way to rest). With
    /// it, avoid_avatars_by_priority decides nothing: every avatar assumes the same of all.
    bool avoid_avatars_reserve = true;
    float command_mu_aging = 0.125f;  ///< eq. 7.5 while following a command, per second
    float mu_aging = 0.25f;           ///< eq. 7.5 otherwise (idle; dodging's goal_depth_aging)
    float mu_depth = 0.5f;            ///< eq. 7.12, per second
    float mu_blood = 0.02f;           ///< eq. 7.13, per health point
    float alert_range_m = 2.0f;       ///< D_max (= MinDistance of Figures 6.18-6.19)
    float damage_per_hit = 10.0f;     ///< predicted health lost per rocket hit
    float body_height_m = 1.0f;       ///< height of a node's position for the avoid rates
    float still_radius_m = 0.1f;      ///< without a command, a node this near the root stays
    /// M_position of a node that moves the avatar when there is no command (one that keeps it
    /// within still_radius_m scores 1): an avatar nobody steers stays where it is, so that it
    /// meets the next rocket standing, the state it dodges best from.
    float idle_match = 0.5f;
    /// Dodging analyses compare leaves at a common horizon: a leaf's health also loses the
    /// rockets that would hit it were the avatar to hold the leaf's last pose until each
    /// rocket's predicted end, so a shallow leaf that ends before a rocket arrives no longer
    /// looks perfect.
    bool common_horizon = true;
    /// Dodging analyses break ties of health by the shorter clip (advance seconds) before the
    /// avoid rate: a rocket launched while a clip plays can only change what follows it, so a
    /// short clip keeps the avatar able to react (reaction latency).
    bool prefer_short_clips_when_dodging = true;
    /// A tree tracks only the rockets whose flight comes within reach of its nodes (see
    /// MotionTree::setThreats); false: every live rocket (up to 32). Either way the scores are
    /// the same; the filter only spares the work for rockets that cannot matter.
    bool filter_threats_by_reach = true;
    /// With a motion graph of exits inside clips: a tree whose pool is full frees everything
    /// below the root's children and grows again from there (TreeCounters::full_prunes). Else,
    /// and with the thesis' graph, it stops growing until commits free nodes. A full tree whose
    /// path ahead has no branches frees nothing at a commit, and would follow that path blind:
    /// with exits inside clips most pieces have one successor.
    bool prune_when_full = true;

    /// What a tree in a given state plans with: dodging (any threat), following a command (a
    /// command and no threat), or idle (neither).
    Strategy strategy(bool dodging) const { return dodging ? dodge_strategy : command_strategy; }
    float horizonS(bool following) const { return following ? command_horizon_s : horizon_s; }
    float muAging(bool following) const { return following ? command_mu_aging : mu_aging; }
};

/// Strategy by name: goal_aging, goal_only, breadth_first, goal_depth, goal_depth_aging.
std::optional<Strategy> strategyFromName(const std::string& name);
/// Analysis by name: best_path, best_subtree, root_children.
std::optional<Analysis> analysisFromName(const std::string& name);
std::string strategyName(Strategy s);
std::string analysisName(Analysis a);

/// Reads settings from a JSON object (every field optional; unknown fields and bad values are
/// errors naming the field). Throws std::invalid_argument.
PlannerSettings plannerSettingsFromJson(const nlohmann::json& object, PlannerSettings base = {});

}  // namespace feint::planner
