#include "planner/MotionTree.h"

#include "TinyWorld.h"
#include "world/SegmentHitsBox.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>

using namespace feint;
using namespace feint::planner;
using feint::test::kStand;
using feint::test::kTurnLeft;
using feint::test::kWalk;

namespace {

struct Fixture {
    motion::MotionLibrary library = test::tinyLibrary();
    world::ClipVolumes volumes{library};
    world::Scene scene;
    PlannerSettings settings;

    explicit Fixture(world::Scene s) : scene(std::move(s)) {}

    MotionTree tree() { return MotionTree({&library, &volumes, &scene}, settings); }
};

motion::MotionSegment standing() {
    return {kStand, 0.0, {}};
}

int countNodes(const MotionTree& tree, const std::function<bool(const TreeNode&)>& pred) {
    int count = 0;
    for (NodeIndex i = 0; i < static_cast<NodeIndex>(tree.pool().highWater()); ++i) {
        const TreeNode& n = tree.pool()[i];
        if ((n.flags & TreeNode::kInUse) != 0 && pred(n)) {
            ++count;
        }
    }
    return count;
}

// The node reached from the root through children of the given clips, in order.
const TreeNode& nodeAt(const MotionTree& tree, std::initializer_list<int> clips) {
    NodeIndex i = tree.root();
    for (int clip : clips) {
        NodeIndex c = tree.pool()[i].first_child;
        while (c != kNoNode && tree.pool()[c].clip != clip) {
            c = tree.pool()[c].next_sibling;
        }
        REQUIRE(c != kNoNode);
        i = c;
    }
    return tree.pool()[i];
}

}  // namespace

TEST_CASE("MotionTree: a node budget is spent exactly and each expansion adds every successor") {
    Fixture f(test::boxScene({}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    PlanBudget budget = PlanBudget::nodes(10);
    CHECK(tree.grow(budget) == 10);
    CHECK(budget.spent() == 10);
    CHECK(tree.nodeCount() == 1 + 10 * 3);
    CHECK(tree.counters().expansions_since_commit == 10);
}

TEST_CASE("MotionTree: command forward commits the walk, the chosen subtree is kept") {
    Fixture f(test::boxScene({}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    tree.setCommand(glm::vec2(0.0f, 1.0f));
    PlanBudget budget = PlanBudget::nodes(30);
    tree.grow(budget);
    const std::int64_t before = static_cast<std::int64_t>(tree.nodeCount());
    const motion::MotionSegment next = tree.commit();
    CHECK(next.clip == kWalk);
    CHECK(next.start_time_s == Approx(15.0 / 30.0));  // stand's 16 frames minus the blend
    const TreeCounters& c = tree.counters();
    CHECK(c.last_remaining == static_cast<std::int64_t>(tree.nodeCount()));
    CHECK(c.last_remaining + c.last_deleted == before);
    CHECK(c.last_remaining > 1);  // work under the chosen child survived
    CHECK(c.last_expansions == 30);
    CHECK(tree.pool()[tree.root()].depth == 0);
    CHECK(countNodes(tree, [](const TreeNode& n) { return n.t_rel_s < 0.0f; }) == 0);
}

TEST_CASE("MotionTree: collided nodes are dead leaves and the avatar walks around a wall") {
    // A wall 1.5 m ahead, wide and tall: walking straight on collides.
    Fixture f(test::boxScene({{-3.0f, 0.0f, 1.5f, 3.0f, 3.0f, 2.0f}}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    tree.setCommand(glm::vec2(0.0f, 1.0f));
    for (int i = 0; i < 12; ++i) {
        PlanBudget budget = PlanBudget::nodes(200);
        tree.grow(budget);
        CHECK(countNodes(tree, [](const TreeNode& n) {
                  return n.collided() && n.first_child != kNoNode;
              }) == 0);
        tree.commit();
    }
    CHECK(tree.counters().all_collided_commits == 0);
    CHECK(tree.counters().commits == 12);
}

TEST_CASE("MotionTree: following a command, a node's term in Figure 6.6 is the way it gains") {
    // Hand-computed on the tiny library: a walk makes 1 m, a turn and a stand none; M_path is
    // the product of the preferences (walk 1, turn 0.8, stand 0.5) from the root's child down.
    Fixture f(test::boxScene({}));
    f.settings.command_strategy = Strategy::BreadthFirst;  // complete to depth 4: 1+3+9+27
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    tree.setCommand(glm::vec2(0.0f, 1.0f));
    PlanBudget budget = PlanBudget::nodes(1 + 3 + 9 + 27);
    tree.grow(budget);
    CHECK(nodeAt(tree, {kWalk}).priority == Approx(1.0f));
    CHECK(nodeAt(tree, {kWalk, kWalk}).priority == Approx(1.0f));  // 1 m more
    // A stand keeps the metre made before it and adds none (summing W_expand counted it again).
    CHECK(nodeAt(tree, {kWalk, kStand}).priority == Approx(0.0f));
    CHECK(nodeAt(tree, {kStand, kWalk}).priority == Approx(0.5f));  // 1 m at M_path 0.5
    // Walk, turn, turn (now facing back), walk back to the origin: 1 m lost at M_path 0.64.
    CHECK(nodeAt(tree, {kWalk, kTurnLeft, kTurnLeft, kWalk}).priority == Approx(-0.64f));
    // Summed along the path (Figure 6.6): the way made where it ends, each metre at its M_path.
    float sum = 0.0f;
    for (const TreeNode* n = &nodeAt(tree, {kWalk, kTurnLeft, kTurnLeft, kWalk}); n->depth > 0;
         n = &tree.pool()[n->parent]) {
        sum += n->priority;
    }
    CHECK(sum == Approx(1.0f - 0.64f));
    CHECK(tree.pool()[tree.chooseChild().child].clip == kWalk);
}

TEST_CASE("MotionTree: a changed command re-scores the tree before the next commit") {
    Fixture f(test::boxScene({}));
    f.settings.command_mu_aging = 0.25f;  // the tiny world's clips are sized for a 4 s horizon
    f.settings.command_horizon_s = 4.0f;
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    tree.setCommand(glm::vec2(0.0f, 1.0f));
    PlanBudget budget = PlanBudget::nodes(40);
    tree.grow(budget);
    const std::int64_t rescores = tree.counters().rescores;
    tree.setCommand(glm::vec2(1.0f, 0.0f));  // to the avatar's left
    CHECK(tree.counters().rescores == rescores + 1);
    // Grown for forward, the tree holds walks ahead, which make no way to the left: the
    // re-scored walk chain is worth nothing, and what the tree grows next turns.
    PlanBudget more = PlanBudget::nodes(40);
    tree.grow(more);
    CHECK(tree.commit().clip == kTurnLeft);
}

TEST_CASE("MotionTree: a full pool is counted and the avatar keeps committing") {
    Fixture f(test::boxScene({}));
    f.settings.node_capacity = 16;
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    PlanBudget budget = PlanBudget::nodes(100);
    tree.grow(budget);
    CHECK(tree.counters().pool_full > 0);
    CHECK(tree.nodeCount() <= 16);
    for (int i = 0; i < 5; ++i) {
        const motion::MotionSegment s = tree.commit();
        CHECK(f.library.hasClip(s.clip));
        PlanBudget more = PlanBudget::nodes(100);
        tree.grow(more);
    }
}

TEST_CASE("MotionTree: an empty tree at commit time is expanded at once") {
    Fixture f(test::boxScene({}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    const motion::MotionSegment s = tree.commit();
    CHECK(tree.counters().forced_expansions == 1);
    CHECK(f.library.hasClip(s.clip));
}

TEST_CASE("MotionTree: when every child collides, the least bad is played and counted") {
    // A box around the avatar: every successor collides at its first frame.
    Fixture f(test::boxScene({{-1.0f, 0.0f, -1.0f, 1.0f, 3.0f, 1.0f}}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    PlanBudget budget = PlanBudget::nodes(5);
    tree.grow(budget);
    CHECK(tree.nodeCount() == 4);  // the root's children are dead leaves: nothing more grows
    const motion::MotionSegment s = tree.commit();
    CHECK(tree.counters().all_collided_commits == 1);
    CHECK(s.clip == kWalk);  // all collide at frame 0: the highest preference
}

TEST_CASE("MotionTree: rockets predict hits, whether known before or after expansion") {
    Fixture f(test::boxScene({}));
    // Crosses x = 0 at z = 0.5, chest height, at t = 1 s: where the walk child is then.
    RocketThreat rocket{7, {-10.0f, 1.2f, 0.5f}, {10.0f, 0.0f, 0.0f}, 0.0, 3.0};
    Threats threats;
    threats.rockets.push_back(rocket);

    auto hitChildren = [](const MotionTree& tree) {
        std::vector<int> clips;
        for (NodeIndex c = tree.pool()[tree.root()].first_child; c != kNoNode;
             c = tree.pool()[c].next_sibling) {
            if (tree.pool()[c].own_hits != 0) {
                clips.push_back(tree.pool()[c].clip);
            }
        }
        return clips;
    };

    MotionTree before = f.tree();
    before.reset(standing(), 100.0f);
    before.setThreats(threats);
    PlanBudget b1 = PlanBudget::nodes(1);
    before.grow(b1);

    MotionTree after = f.tree();
    after.reset(standing(), 100.0f);
    PlanBudget b2 = PlanBudget::nodes(1);
    after.grow(b2);
    after.setThreats(threats);

    CHECK(hitChildren(before) == std::vector<int>{kWalk});
    CHECK(hitChildren(after) == std::vector<int>{kWalk});
    // Dodging chooses a child whose best leaf keeps full health.
    CHECK(before.commit().clip != kWalk);
    // The rocket ends: its predictions are cleared.
    after.setThreats(Threats{});
    CHECK(hitChildren(after).empty());
}

TEST_CASE(
    "MotionTree: a rocket taken late marks every node it meets, and skips what it flew past") {
    Fixture f(test::boxScene({}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    PlanBudget budget = PlanBudget::nodes(80);
    tree.grow(budget);
    // Along x at chest height, past x = 0 at z = 0.5 at t = 1 s and at z = 1.5 at t = 2 s,
    // then away at 20 m/s: the nodes there meet them, and those that start later are behind
    // them.
    Threats threats;
    threats.rockets.push_back({7, {-20.0f, 1.2f, 0.5f}, {20.0f, 0.0f, 0.0f}, 0.0, 3.0});
    threats.rockets.push_back({8, {-40.0f, 1.2f, 1.5f}, {20.0f, 0.0f, 0.0f}, 0.0, 4.0});
    // Far to the side, flying along z: no node comes near it.
    threats.rockets.push_back({9, {6.0f, 1.2f, -20.0f}, {0.0f, 0.0f, 20.0f}, 0.0, 2.0});
    tree.setThreats(threats);

    // Every node against both rockets, frame by frame, part by part (the reference).
    const double dt = 1.0 / f.volumes.fps();
    const auto meets = [&](const TreeNode& n, const RocketThreat& r) {
        const motion::PlacementTransform placement(n.placement);
        const int frames = f.volumes.frameCount(n.clip);
        for (int frame = 0; frame < frames; ++frame) {
            const double t0 = std::max(r.launch_time_s, n.t_rel_s + frame * dt);
            const double t1 = std::min(r.end_time_s, n.t_rel_s + (frame + 1) * dt);
            for (std::size_t part = 0; t0 <= t1 && part < motion::kBodyPartCount; ++part) {
                if (world::segmentHitsBox(r.positionAt(t0), r.positionAt(t1),
                                          f.volumes.partBox(n.clip, frame, part, placement))) {
                    return true;
                }
            }
        }
        return false;
    };
    int met = 0;
    for (NodeIndex i = 0; i < static_cast<NodeIndex>(tree.pool().highWater()); ++i) {
        const TreeNode& n = tree.pool()[i];
        if ((n.flags & TreeNode::kInUse) == 0 || i == tree.root() || n.dead()) {
            continue;
        }
        const bool expected = std::any_of(threats.rockets.begin(), threats.rockets.end(),
                                          [&](const RocketThreat& r) { return meets(n, r); });
        met += expected ? 1 : 0;
        CHECK((n.own_hits != 0) == expected);
    }
    CHECK(met >= 2);
    const auto below_root = static_cast<std::int64_t>(tree.nodeCount()) - 1;
    CHECK(tree.counters().rockets_tracked == 3);
    // Each rocket checks the nodes that start before it has passed them, the third none.
    CHECK(tree.counters().rocket_checked_nodes > 0);
    CHECK(tree.counters().rocket_checked_nodes < below_root / 2);
}

TEST_CASE("MotionTree: rockets out of the tree's reach are left out until the tree spreads") {
    Fixture f(test::boxScene({}));
    MotionTree probe = f.tree();
    const float margin = probe.reachMarginM();
    REQUIRE(margin > f.settings.alert_range_m);
    auto minAvoid = [](const MotionTree& tree) {
        float lowest = 1.0f;
        for (NodeIndex i = 0; i < static_cast<NodeIndex>(tree.pool().highWater()); ++i) {
            const TreeNode& n = tree.pool()[i];
            if ((n.flags & TreeNode::kInUse) != 0 && i != tree.root()) {
                lowest = std::min(lowest, n.avoid);
            }
        }
        return lowest;
    };
    // Flies along z, 12 m beyond the margin to the side: farther than 8 s (the command horizon)
    // of 1 m/s walking can take any node.
    Threats side;
    side.rockets.push_back({1, {margin + 12.0f, 1.2f, -10.0f}, {0.0f, 0.0f, 10.0f}, 0.0, 3.0});
    // Crosses the forward path 1.5 m beyond the margin ahead of the root.
    Threats ahead;
    ahead.rockets.push_back({2, {-10.0f, 1.2f, margin + 1.5f}, {10.0f, 0.0f, 0.0f}, 0.0, 3.0});

    MotionTree plain = f.tree();
    MotionTree sideways = f.tree();
    MotionTree forward = f.tree();
    for (MotionTree* t : {&plain, &sideways, &forward}) {
        t->reset(standing(), 100.0f);
        t->setCommand(glm::vec2(0.0f, 1.0f));
    }
    sideways.setThreats(side);
    forward.setThreats(ahead);
    CHECK(sideways.counters().rockets_out_of_reach == 1);
    CHECK(forward.counters().rockets_out_of_reach == 1);
    for (int i = 0; i < 3; ++i) {
        for (MotionTree* t : {&plain, &sideways, &forward}) {
            PlanBudget budget = PlanBudget::nodes(200);
            t->grow(budget);
        }
        // No node comes near the side rocket: it changes nothing.
        CHECK(minAvoid(sideways) == 1.0f);
        CHECK(sideways.commit().clip == plain.commit().clip);
        forward.commit();
    }
    // The forward tree spread to the rocket ahead: it was taken and lowers avoid rates.
    CHECK(minAvoid(forward) < 1.0f);
}

TEST_CASE("MotionTree: breadth-first expands shallowest first, max depth caps the tree") {
    Fixture f(test::boxScene({}));
    f.settings.command_strategy = Strategy::BreadthFirst;
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    PlanBudget budget = PlanBudget::nodes(4);
    tree.grow(budget);
    CHECK(tree.nodeCount() == 13);
    CHECK(countNodes(tree, [](const TreeNode& n) { return n.depth == 1 && !n.expanded(); }) == 0);

    Fixture g(test::boxScene({}));
    g.settings.max_depth = 2;
    MotionTree capped = g.tree();
    capped.reset(standing(), 100.0f);
    PlanBudget lots = PlanBudget::nodes(1000);
    CHECK(capped.grow(lots) == 4);  // the root and its 3 children; depth-2 nodes stay leaves
    CHECK(countNodes(capped, [](const TreeNode& n) { return n.depth > 2; }) == 0);
}

TEST_CASE("MotionTree: the same inputs give the same committed clips") {
    Fixture f(test::boxScene({{-3.0f, 0.0f, 3.0f, 0.5f, 3.0f, 3.5f}}));
    auto run = [&f]() {
        MotionTree tree = f.tree();
        tree.reset(standing(), 100.0f);
        tree.setCommand(glm::vec2(0.0f, 1.0f));
        std::vector<int> clips;
        for (int i = 0; i < 20; ++i) {
            PlanBudget budget = PlanBudget::nodes(60);
            tree.grow(budget);
            clips.push_back(tree.commit().clip);
        }
        return clips;
    };
    CHECK(run() == run());
}

TEST_CASE("MotionTree: nodes beyond the planning horizon are not expanded") {
    Fixture f(test::boxScene({}));
    // A command and no threat: the command horizon applies (the dodging and idle one, 6 s here,
    // would allow more).
    f.settings.command_horizon_s = 2.0f;
    f.settings.horizon_s = 6.0f;
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    tree.setCommand(glm::vec2(0.0f, 1.0f));
    PlanBudget budget = PlanBudget::nodes(100000);
    const std::int64_t done = tree.grow(budget);
    CHECK(done < 100000);  // the frontier ran dry within the horizon
    CHECK(countNodes(tree, [](const TreeNode& n) { return n.expanded() && n.t_rel_s >= 2.0f; }) ==
          0);
    CHECK(countNodes(tree, [](const TreeNode& n) {
              return !n.expanded() && n.t_rel_s < 2.0f && !n.dead();
          }) == 0);
}

TEST_CASE("PlannerSettings: the horizon, idle and dodge-analysis fields load and are checked") {
    const PlannerSettings s = plannerSettingsFromJson(nlohmann::json::parse(
        R"({"horizon_s": 6, "command_horizon_s": 7, "idle_match": 0.25, "common_horizon": false,
            "prefer_short_clips_when_dodging": false})"));
    CHECK(s.horizon_s == Approx(6.0f));
    CHECK(s.command_horizon_s == Approx(7.0f));
    CHECK(s.idle_match == Approx(0.25f));
    CHECK_FALSE(s.common_horizon);
    CHECK_FALSE(s.prefer_short_clips_when_dodging);
    CHECK_THROWS_WITH(plannerSettingsFromJson(nlohmann::json::parse(R"({"common_horizon": 1})")),
                      Catch::Contains("common_horizon"));
    CHECK_THROWS_WITH(plannerSettingsFromJson(nlohmann::json::parse(R"({"idle_match": 2})")),
                      Catch::Contains("idle_match"));
}

namespace {

/// A standing avatar's tree grown by 20 nodes, and a rocket crossing in front of it: what the
/// threat-serial tests ask about, before the second rocket (secondRocket) of the next ticks.
struct WaitingTree {
    Fixture f{test::boxScene({})};
    MotionTree tree = f.tree();
    PlanBudget budget = PlanBudget::nodes(20);
    Threats sky;

    WaitingTree() {
        tree.reset(standing(), 100.0f);
        tree.grow(budget);
        sky.rockets.push_back({1, {-10.0f, 1.2f, 1.0f}, {10.0f, 0.0f, 0.0f}, 0.0, 3.0});
    }
};

/// The rocket of the next ticks, crossing the other way.
RocketThreat secondRocket() {
    return {2, {10.0f, 1.2f, -1.0f}, {-10.0f, 0.0f, 0.0f}, 0.0, 3.0};
}

}  // namespace

TEST_CASE("MotionTree: threats with a serial are matched once for threatWork and setThreats") {
    WaitingTree w;
    MotionTree& tree = w.tree;
    const Threats& sky = w.sky;
    // No serial: every call looks.
    const std::int64_t before = tree.counters().threat_looks;
    const std::int64_t work = tree.threatWork(sky);
    CHECK(work > 0);
    tree.threatWork(sky);
    CHECK(tree.counters().threat_looks == before + 2);
    // A serial: threatWork looks, setThreats uses its answer; after setThreats the tree has
    // changed, so the next question looks again and finds nothing left to do.
    Threats numbered = sky;
    numbered.rockets.push_back(secondRocket());
    numbered.serial = 7;
    const std::int64_t looked = tree.counters().threat_looks;
    CHECK(tree.threatWork(numbered) > 0);
    CHECK(tree.threatWork(numbered) > 0);
    tree.setThreats(numbered);
    CHECK(tree.counters().threat_looks == looked + 1);
    CHECK(tree.threatWork(numbered) == 0);
    CHECK(tree.counters().threat_looks == looked + 2);
    // The same threats without the serial give the same answer as with it.
    Threats plain = numbered;
    plain.serial = 0;
    CHECK(tree.threatWork(plain) == 0);
}

TEST_CASE("MotionTree: a tree left waiting answers its last look's work without looking again") {
    WaitingTree w;
    MotionTree& tree = w.tree;
    Threats& sky = w.sky;
    sky.serial = 1;
    const std::int64_t looked = tree.counters().threat_looks;
    const std::int64_t work = tree.threatWork(sky);
    CHECK(work > 0);
    // The next ticks' threats, the tree unchanged (it waited): the same work, no new look.
    Threats later = sky;
    later.rockets.push_back(secondRocket());
    later.serial = 2;
    CHECK(tree.threatWork(later) == work);
    later.serial = 3;
    CHECK(tree.threatWork(later) == work);
    CHECK(tree.counters().threat_looks == looked + 1);
    // When it goes, setThreats looks at what is there now and takes both rockets.
    tree.setThreats(later);
    CHECK(tree.counters().threat_looks == looked + 2);
    CHECK(tree.counters().rockets_tracked == 2);
    // A tree that grew has changed: it looks again.
    tree.grow(w.budget);
    later.serial = 4;
    tree.threatWork(later);
    CHECK(tree.counters().threat_looks == looked + 3);
}

TEST_CASE("MotionTree: a sky with more rockets than slots is looked at once, ranked after") {
    // threatWork leaves the ranking out; setThreats of the same threats ranks what that look
    // took instead of looking again, and tracks what a tree that never asked threatWork tracks.
    Fixture f(test::boxScene({}));
    MotionTree asked = f.tree();
    MotionTree told = f.tree();
    for (MotionTree* tree : {&asked, &told}) {
        tree->reset(standing(), 100.0f);
        PlanBudget budget = PlanBudget::nodes(20);
        tree->grow(budget);
    }
    Threats sky;
    sky.serial = 11;
    constexpr int kSlots = 32;  // the rockets a tree tracks at most
    const int rockets = kSlots + 8;
    for (int i = 0; i < rockets; ++i) {
        // All passing by within a couple of metres, the nearer ones first and last alike.
        const float z = -2.0f + 4.0f * static_cast<float>(i) / static_cast<float>(rockets - 1);
        sky.rockets.push_back(
            {static_cast<std::uint32_t>(i + 1), {-10.0f, 1.2f, z}, {10.0f, 0.0f, 0.0f}, 0.0, 3.0});
    }
    const std::int64_t looked = asked.counters().threat_looks;
    CHECK(asked.threatWork(sky) > 0);
    asked.setThreats(sky);
    CHECK(asked.counters().threat_looks == looked + 1);
    told.setThreats(sky);
    CHECK(asked.counters().rockets_tracked == kSlots);
    CHECK(told.counters().rockets_tracked == asked.counters().rockets_tracked);
    CHECK(asked.counters().rockets_passed_over == rockets - kSlots);
    CHECK(told.counters().rockets_passed_over == asked.counters().rockets_passed_over);
    CHECK(told.threatWork(sky) == asked.threatWork(sky));
}

TEST_CASE("MotionTree: threatWork is what setThreats walks: nothing when nothing changes") {
    Fixture f(test::boxScene({}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    PlanBudget budget = PlanBudget::nodes(20);
    tree.grow(budget);
    const auto nodes = static_cast<std::int64_t>(tree.nodeCount());
    const float margin = tree.reachMarginM();
    Threats none;
    CHECK(tree.threatWork(none) == 0);
    // One rocket across the tree, one far to the side: a walk for the one taken, one re-score.
    Threats two;
    two.rockets.push_back({1, {-10.0f, 1.2f, 1.0f}, {10.0f, 0.0f, 0.0f}, 0.0, 3.0});
    two.rockets.push_back({2, {margin + 12.0f, 1.2f, -10.0f}, {0.0f, 0.0f, 10.0f}, 0.0, 3.0});
    CHECK(tree.threatWork(two) == 2 * nodes);
    tree.setThreats(two);
    // Taken and left out: the same threats again change nothing.
    CHECK(tree.threatWork(two) == 0);
    // The taken one ends: a re-score.
    Threats far;
    far.rockets.push_back(two.rockets[1]);
    CHECK(tree.threatWork(far) == nodes);
}

TEST_CASE("MotionTree: with more rockets in reach than slots, the nearest are tracked") {
    Fixture f(test::boxScene({}));
    MotionTree tree = f.tree();
    tree.reset(standing(), 100.0f);
    PlanBudget grow = PlanBudget::nodes(50);
    tree.grow(grow);
    // 32 rockets crossing 6 m ahead fill the slots; 8 more then cross the avatar's own spot.
    Threats sky;
    for (std::uint32_t k = 0; k < 32; ++k) {
        sky.rockets.push_back({k + 1,
                               {-10.0f, 1.2f, 6.0f + 0.01f * static_cast<float>(k)},
                               {10.0f, 0.0f, 0.0f},
                               0.0,
                               3.0});
    }
    tree.setThreats(sky);
    CHECK(tree.counters().rockets_evicted == 0);
    for (std::uint32_t k = 0; k < 8; ++k) {
        sky.rockets.push_back({100 + k,
                               {-10.0f, 1.2f, 0.01f * static_cast<float>(k)},
                               {10.0f, 0.0f, 0.0f},
                               0.0,
                               3.0});
    }
    CHECK(tree.threatWork(sky) > 0);
    tree.setThreats(sky);
    // The eight through the avatar's spot took the slots of the eight farthest ahead.
    CHECK(tree.counters().rockets_evicted == 8);
    CHECK(tree.counters().rockets_passed_over == 0);
    // Whatever stands still is predicted hit: the near rockets are in its score.
    CHECK(countNodes(tree, [](const TreeNode& n) { return n.clip == kStand && n.own_hits != 0; }) >
          0);
    // Nothing changes now: the farthest ones are passed over, not taken again.
    CHECK(tree.threatWork(sky) == 0);
    tree.setThreats(sky);
    CHECK(tree.counters().rockets_evicted == 8);
    CHECK(tree.counters().rockets_passed_over == 8);
}
