// A walking library cut from the shared CMU takes (131_01, 131_02) at their heel strikes.

#include "DefaultLibraryFixture.h"
#include "MocapFixture.h"

#include "motion/BvhImporter.h"
#include "motion/BvhParser.h"
#include "motion/BvhSkeletonMap.h"
#include "motion/ClipAnalysis.h"
#include "motion/MocapWalk.h"
#include "motion/MotionLibraryFile.h"
#include "motion/PoseDistance.h"
#include "motion/StopPaths.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

using namespace feint::motion;

namespace {

const std::string kCmuMap = std::string(FEINT_SCENARIOS_DIR) + "/motions/bvh-maps/cmu-3dsmax.json";

std::vector<MocapTake> cmuTakes() {
    const BvhSkeletonMap map = loadBvhSkeletonMap(kCmuMap);
    BvhImportSettings settings;
    settings.scale_to_figure = true;
    std::vector<MocapTake> takes;
    for (const std::string name : {"131_01", "131_02"}) {
        const std::string path = feint::motion::test::mocapDir() + "/" + name + ".bvh";
        takes.push_back({name, importBvh(loadBvh(path), map, settings, path).frames});
    }
    return takes;
}

}  // namespace

TEST_CASE("Mocap walk: the CMU takes cut at their heel strikes make a library that can stop",
          "[motion][mocap]") {
    if (!feint::motion::test::mocapPresent() || !feint::motion::test::mocapPresent("131_02.bvh")) {
        return;
    }
    const std::vector<MocapTake> takes = cmuTakes();
    const MocapWalkSettings settings;
    const MocapWalk walk = buildMocapWalk(takes, settings);
    const MotionLibrary& lib = walk.library;
    REQUIRE(walk.cuts.size() == lib.clips().size());
    CHECK(lib.clip(1).name == "Stand");
    const int n = lib.blendFrames();
    std::map<int, int> steps_by_take;
    for (const MocapCut& cut : walk.cuts) {
        const Clip& clip = lib.clip(cut.clip);
        INFO(clip.name);
        CHECK(clip.frameCount() == cut.end - cut.first);
        if (cut.kind == MocapCutKind::Step && !cut.inverse) {
            ++steps_by_take[cut.take];
            // A step starts where its stance foot comes down and ends where the other one does.
            const std::vector<Stance> stances = footStances(clip, lib.skeleton(), 0.06f);
            const bool planted_at_start =
                std::any_of(stances.begin(), stances.end(),
                            [&](const Stance& s) { return s.foot == cut.stance && s.first <= 1; });
            CHECK(planted_at_start);
        }
        if (cut.inverse) {
            CHECK(clip.inverse_of != 0);
            CHECK(walk.cuts[static_cast<std::size_t>(clip.inverse_of - 1)].kind == cut.kind);
        }
    }
    // Each take walks several steps (131_01: 9, 131_02: 15 as cut on 2026-12-24).
    CHECK(steps_by_take[0] >= 6);
    CHECK(steps_by_take[1] >= 10);
    // Within a take, a forward step goes on into the clip cut after it: the same frames.
    for (std::size_t i = 0; i + 1 < walk.cuts.size(); ++i) {
        const MocapCut& a = walk.cuts[i];
        const MocapCut& b = walk.cuts[i + 1];
        if (a.inverse || b.inverse || a.take != b.take || a.kind == MocapCutKind::Stand) {
            continue;
        }
        INFO(lib.clip(a.clip).name << " -> " << lib.clip(b.clip).name);
        const std::vector<int>& next = lib.clip(a.clip).next;
        CHECK(std::find(next.begin(), next.end(), b.clip) != next.end());
        CHECK(b.first == a.end - n);
    }
    // Every transition found between takes is within the pose distance it was found at.
    std::vector<ClipJoints> joints;
    for (const Clip& c : lib.clips()) {
        joints.push_back(clipJoints(c, lib.skeleton()));
    }
    CHECK(walk.links.size() > 20);
    for (const MocapLink& link : walk.links) {
        const WindowGap gap =
            windowGap(lib.clip(link.from), joints[static_cast<std::size_t>(link.from - 1)],
                      lib.advanceFrames(link.from), lib.clip(link.to),
                      joints[static_cast<std::size_t>(link.to - 1)], 0, n);
        CHECK(gap.joint_m <= settings.max_joint_gap_m + 1e-6f);
    }
    // The standing clips play on in place, and every clip has a way to one of them: a
    // neighbour's reservation, and the planner's way to rest, exist for every clip.
    const StopPaths stops(lib);
    int resting = 0;
    for (const Clip& clip : lib.clips()) {
        INFO(clip.name);
        CHECK(stops.reachesRest(clip.id));
        if (walk.cuts[static_cast<std::size_t>(clip.id - 1)].kind == MocapCutKind::Stand) {
            CHECK(stops.rests(clip.id));
            ++resting;
        }
    }
    CHECK(resting == 4);
    // Written and read back, the same library.
    const MotionLibrary again =
        parseMotionLibrary(motionLibraryToJson(lib, "mocap walk test"), "mocap walk test");
    REQUIRE(again.clips().size() == lib.clips().size());
    for (const Clip& c : lib.clips()) {
        CHECK(again.clip(c.id).next == c.next);
        CHECK(again.clip(c.id).frameCount() == c.frameCount());
    }
}

TEST_CASE("Mocap walk: a take that never stands still is refused, naming it", "[motion]") {
    // The default library's walking cycle, played on: a walk with no stand before or after it.
    const MotionLibrary& lib = feint::motion::test::defaultLibrary();
    MocapTake take{"walking on", {}};
    for (int k = 0; k < 6; ++k) {
        for (const int id : {2, 3}) {
            const std::vector<Pose>& frames = lib.clip(id).frames;
            take.frames.insert(take.frames.end(), frames.begin(), frames.end());
        }
    }
    CHECK_THROWS_WITH(buildMocapWalk({take}, MocapWalkSettings{}),
                      Catch::Contains("take 'walking on'") && Catch::Contains("stands still"));
    CHECK_THROWS_WITH(buildMocapWalk({}, MocapWalkSettings{}), Catch::Contains("at least one"));
}
