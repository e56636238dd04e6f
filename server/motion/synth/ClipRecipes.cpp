#include "motion/synth/ClipRecipes.h"

#include "motion/Clip.h"
#include "motion/PlacedPose.h"
#include "motion/synth/CollapseBuilder.h"
#include "motion/synth/ContactAnchor.h"
#include "motion/synth/CrawlBuilder.h"
#include "motion/synth/Curves.h"
#include "motion/synth/GaitBuilder.h"
#include "motion/synth/PoseRig.h"

#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace feint::motion::synth {
namespace {

constexpr float kFootSide = 0.09f;      // feet under the hips (metres to each side of the root)
constexpr double kForever = 1.0e4;      // a plant that never lifts (frames)
constexpr double kDoubleSupport = 3.0;  // frames both feet are down after a heel strike
constexpr int kHandSpring = 21;
constexpr int kFlipTurn = 22;
// A hand or foot corner this near the ground holds its place (metres): MANN's skating counts a
// foot below 2.5 cm.
constexpr float kAnchorContactM = 0.025f;
// A side step's swing: lower than a walk's, clear of the skating threshold (5 cm) all the same
// (its toes do not lift, so its heel is as high as its ankle's lift), and its knees out.
constexpr float kSideStepHeight = 0.07f;
constexpr float kSideStepClearance = 0.052f;
constexpr float kSideStepKneeOut = 1.2f;  // radians from forward toward the knee's own side

using Curve = RootPath::Curve;

Curve constant(double value) {
    return [value](double) { return value; };
}

// The speed (per frame) of a distance covered along an ease from frame a to b.
Curve easedSpeed(double distance, double a, double b) {
    return [=](double f) {
        if (f <= a || f >= b) {
            return 0.0;
        }
        const double s = (f - a) / (b - a);
        return distance * 6.0 * s * (1.0 - s) / (b - a);
    };
}

glm::vec2 sideOf(float yaw, float left_m) {
    return glm::vec2(std::cos(yaw), -std::sin(yaw)) * left_m;
}

Plant standing(double lift, glm::vec2 position, float yaw = 0.0f) {
    return {-kForever, lift, position, yaw};
}

/// The steady gait's timing. Phase 0 is the left heel strike, 0.5 the right one; the walk
/// clips are cut so that a clip's last `blend_frames` frames are the first ones of the clip
/// that follows (the advance of Walk forward 1 is its frames minus the blend, and so on).
/// Each foot is planted under where the root is halfway through that foot's stance, so both
/// steps have the same length although the two half cycles last 17 and 22 frames.
struct Gait {
    double v;      // speed (metres per frame)
    double half1;  // frames from the left heel strike to the right one (WF1's advance)
    double half2;  // frames from the right heel strike to the left one (WF2's advance)

    double leftLead() const { return (half1 + kDoubleSupport) / 2.0; }
    double rightLead() const { return (half2 + kDoubleSupport) / 2.0; }

    // Phase 0 at frame e: the left foot has just landed ahead, the right is down behind.
    Plant phase0Left(const RootPath& path, double e) const {
        return {e, e + half1 + kDoubleSupport,
                path.offset(e, static_cast<float>(leftLead() * v), kFootSide), path.yaw(e)};
    }
    Plant phase0Right(const RootPath& path, double e) const {
        return {e - half2, e + kDoubleSupport,
                path.offset(e, static_cast<float>(-(half2 - rightLead()) * v), -kFootSide),
                path.yaw(e)};
    }
    // Phase 0.5 at frame e: the right foot has just landed ahead, the left is down behind.
    Plant phase05Right(const RootPath& path, double e) const {
        return {e, e + half2 + kDoubleSupport,
                path.offset(e, static_cast<float>(rightLead() * v), -kFootSide), path.yaw(e)};
    }
    Plant phase05Left(const RootPath& path, double e) const {
        return {e - half1, e + kDoubleSupport,
                path.offset(e, static_cast<float>(-(half1 - leftLead()) * v), kFootSide),
                path.yaw(e)};
    }
};

class Recipes {
  public:
    explicit Recipes(const SynthSettings& settings)
        : m_settings(settings),
          m_gait{settings.walk_speed_mps / settings.fps, 21.0 - settings.blend_frames,
                 26.0 - settings.blend_frames} {}

    std::vector<Pose> frames(int id, int count) const {
        std::vector<Pose> out;
        out.reserve(static_cast<std::size_t>(count));
        const std::function<Pose(double)> at = recipe(id, count);
        for (int f = 0; f < count; ++f) {
            out.push_back(at(f));
        }
        if (id == kHandSpring || id == kFlipTurn) {
            // Keyed angles and a keyed travel: what the acrobatics put on the ground slides
            // unless the ground path follows it.
            anchorContacts(out, m_rig.skeleton(), kAnchorContactM);
        }
        return rebasedFrames(out);
    }

  private:
    SynthSettings m_settings;
    Gait m_gait;
    PoseRig m_rig;

    double hold() const { return m_settings.blend_frames; }

    std::function<Pose(double)> recipe(int id, int count) const {
        switch (id) {
            case 1:
                return startWalking();
            case 2:
                return walkForward(true);
            case 3:
                return walkForward(false);
            case 4:
                return stopFromPhase05();
            case 5:
            case 10: {
                auto stop = std::make_shared<GaitBuilder>(stopFromPhase0());
                if (id == 5) {
                    return [stop](double f) { return stop->pose(f); };
                }
                return walkToCrawl(stop, count);
            }
            case 6:
                return turnInPlace(true);
            case 7:
                return turnInPlace(false);
            case 8:
                return walkTurn(count, radians(45.0f));
            case 9:
                return walkTurn(count, radians(-45.0f));
            case 11:
                return crawlForward(count);
            case 12:
                return crawlToWalk(count);
            case 13:
                return stand(count);
            case 14:
                return crawlInPlace(count);
            case 19:
                return sideStep(count, 1.0f);
            case 20:
                return sideStep(count, -1.0f);
            case 21:
                return handSpring(count);
            case 22:
                return flipTurn(count);
            case 23:
                return collapse();
            case 24:
                return lie();
            default:
                throw std::invalid_argument("no recipe for clip " + std::to_string(id));
        }
    }

    // ----- Standing -----------------------------------------------------------------------

    GaitBuilder stillFigure(GaitBuilder::Extra extra = {}) const {
        StepPlan left;
        StepPlan right;
        left.add(standing(kForever, {kFootSide, 0.0f}));
        right.add(standing(kForever, {-kFootSide, 0.0f}));
        return GaitBuilder(m_rig, RootPath::still(), left, right, {}, std::move(extra));
    }

    Pose neutral() const { return stillFigure().pose(0.0); }

    std::function<Pose(double)> stand(int count) const {
        const double a = hold() - 1.0;
        const double b = count - hold();
        auto g = std::make_shared<GaitBuilder>(stillFigure([a, b](double f, BodyState& s) {
            const float e = static_cast<float>(bump(f, a, b));
            const float e2 =
                static_cast<float>(bump(f, a, 0.5 * (a + b)) - bump(f, 0.5 * (a + b), b));
            s.root.x += 0.012f * e;
            s.chest_pitch -= radians(2.0f) * e;
            s.head_yaw += radians(8.0f) * e2;
            s.arms[0].spread += radians(2.0f) * e;
            s.arms[1].spread += radians(2.0f) * e;
        }));
        return [g](double f) { return g->pose(f); };
    }

    std::function<Pose(double)> turnInPlace(bool left) const {
        const float sign = left ? 1.0f : -1.0f;
        const float quarter = sign * 0.5f * kPi;
        // The foot on the side of the turn opens first; two steps each, half the turn a step.
        const double lead_steps[2][2] = {{left ? 6.0 : 5.0, left ? 15.0 : 12.0},
                                         {left ? 26.0 : 21.0, left ? 35.0 : 28.0}};
        const double trail_steps[2][2] = {{left ? 16.0 : 13.0, left ? 25.0 : 20.0},
                                          {left ? 36.0 : 29.0, left ? 45.0 : 36.0}};
        const double end = left ? 46.0 : 37.0;
        auto plan = [&](const double(*steps)[2], float side) {
            StepPlan p;
            p.add(standing(steps[0][0], sideOf(0.0f, side)))
                .add({steps[0][1], steps[1][0], sideOf(0.5f * quarter, side), 0.5f * quarter})
                .add({steps[1][1], kForever, sideOf(quarter, side), quarter});
            return p;
        };
        const StepPlan lead = plan(lead_steps, sign * kFootSide);
        const StepPlan trail = plan(trail_steps, -sign * kFootSide);
        const double start = hold();
        RootPath path(
            constant(0.0), [=](double f) { return quarter * ease(f, start, end); }, constant(0.0),
            -2.0, 60.0);
        GaitStyle style;
        style.arm_swing_per_m = 0.5f;
        style.chest_twist_per_m = 0.0f;
        auto g = std::make_shared<GaitBuilder>(m_rig, path, left ? lead : trail,
                                               left ? trail : lead, style);
        return [g](double f) { return g->pose(f); };
    }

    std::function<Pose(double)> sideStep(int count, float dir) const {
        const double a = hold();
        const double b = count - hold() - 1.0;
        const float step = 0.30f;
        const float travel = dir * 0.5f * kPi;
        RootPath path(easedSpeed(2.0 * step, a, b), constant(0.0), constant(travel), -2.0,
                      count + 2.0);
        StepPlan lead(kSideStepHeight, kSideStepClearance);
        StepPlan trail(kSideStepHeight, kSideStepClearance);
        const float ls = dir * kFootSide;
        lead.add(standing(5, {ls, 0.0f}))
            .add({12, 20, {ls + dir * step, 0.0f}, 0.0f})
            .add({27, kForever, {ls + dir * 2.0f * step, 0.0f}, 0.0f});
        trail.add(standing(13, {-ls, 0.0f}))
            .add({19, 28, {-ls + dir * step, 0.0f}, 0.0f})
            .add({34, kForever, {-ls + dir * 2.0f * step, 0.0f}, 0.0f});
        GaitStyle style;
        style.arm_swing_per_m = 0.0f;
        style.chest_twist_per_m = 0.0f;
        style.lean_at_speed = 0.0f;
        style.toe_lift = 0.0f;
        // Arms a little out and straighter, knees out, while stepping; the neutral stance at the
        // ends.
        const double ramp_in = a + 4.0;
        const double ramp_out = b - 4.0;
        auto stepping = [=](double f, BodyState& s) {
            const float e = static_cast<float>(ease(f, a, ramp_in) * (1.0 - ease(f, ramp_out, b)));
            // While stepping the knees bend out to the sides, along the travel: a knee bent
            // forward to lift its foot would deepen the body side-on, which must fit scene C's
            // narrow gap. At the ends they point forward, as in the neutral stance.
            for (std::size_t side = 0; side < 2; ++side) {
                const float out = (side == 0 ? 1.0f : -1.0f) * kSideStepKneeOut * e;
                s.legs[side].bend_hint = {std::sin(out), 0.0f, std::cos(out)};
            }
            for (LimbGoal& arm : s.arms) {
                arm.spread += 0.07f * e;
                arm.bend -= 0.15f * e;
            }
        };
        auto g = std::make_shared<GaitBuilder>(m_rig, path, dir > 0 ? lead : trail,
                                               dir > 0 ? trail : lead, style, stepping);
        return [g](double f) { return g->pose(f); };
    }

    // ----- Walking ------------------------------------------------------------------------

    RootPath walkPath(Curve speed, Curve yaw, double to) const {
        return RootPath(std::move(speed), std::move(yaw), constant(0.0), -40.0, to + 40.0);
    }

    std::function<Pose(double)> walkForward(bool first_half) const {
        const Gait& g = m_gait;
        RootPath path = walkPath(constant(g.v), constant(0.0), 40.0);
        StepPlan left;
        StepPlan right;
        if (first_half) {
            // Phase 0 -> 0.5.
            left.add(g.phase0Left(path, 0.0));
            right.add(g.phase0Right(path, 0.0)).add(g.phase05Right(path, g.half1));
        } else {
            // Phase 0.5 -> 1.
            right.add(g.phase05Right(path, 0.0));
            left.add(g.phase05Left(path, 0.0)).add(g.phase0Left(path, g.half2));
        }
        auto b = std::make_shared<GaitBuilder>(m_rig, path, left, right);
        return [b](double f) { return b->pose(f); };
    }

    std::function<Pose(double)> walkTurn(int count, float turn) const {
        const Gait& g = m_gait;
        const double e = count - hold();  // phase 0 again here
        const double right_land = e - g.half2;
        // Straight for the first window's plants, turned by the last one's.
        const double from = 10.0;
        const double to = right_land + g.rightLead();
        RootPath path = walkPath(
            constant(g.v), [=](double f) { return turn * ease(f, from, to); }, count);
        StepPlan left;
        StepPlan right;
        Plant l0 = g.phase0Left(path, 0.0);
        l0.lift = right_land + kDoubleSupport;
        left.add(l0).add(g.phase0Left(path, e));
        right.add(g.phase0Right(path, 0.0)).add(g.phase0Right(path, e));
        auto b = std::make_shared<GaitBuilder>(m_rig, path, left, right);
        return [b](double f) { return b->pose(f); };
    }

    std::function<Pose(double)> startWalking() const {
        const Gait& g = m_gait;
        const double e = 42.0;  // phase 0: frames - blend
        RootPath path =
            walkPath([g](double f) { return g.v * ease(f, 5.0, 30.0); }, constant(0.0), 60.0);
        StepPlan left;
        StepPlan right;
        const Plant r1 = g.phase0Right(path, e);
        left.add(standing(r1.land + kDoubleSupport, {kFootSide, 0.0f})).add(g.phase0Left(path, e));
        right.add(standing(8.0, {-kFootSide, 0.0f})).add(r1);
        auto b = std::make_shared<GaitBuilder>(m_rig, path, left, right);
        return [b](double f) { return b->pose(f); };
    }

    // Decelerates from a heel strike at frame 0 to stand with the feet together over the foot
    // that has just landed.
    GaitBuilder stopFromPhase0() const {
        const Gait& g = m_gait;
        const double lead = g.leftLead();
        const double stop = kDoubleSupport + 2.0 * (lead - kDoubleSupport);
        RootPath path =
            walkPath([=](double f) { return g.v * (1.0 - ease(f, kDoubleSupport, stop)); },
                     constant(0.0), 60.0);
        StepPlan left;
        StepPlan right;
        Plant l0 = g.phase0Left(path, 0.0);
        l0.lift = kForever;
        left.add(l0);
        right.add(g.phase0Right(path, 0.0))
            .add({20.0, kForever, l0.position - glm::vec2(2.0f * kFootSide, 0.0f), 0.0f});
        return GaitBuilder(m_rig, path, left, right);
    }

    std::function<Pose(double)> stopFromPhase05() const {
        const Gait& g = m_gait;
        const double lead = g.rightLead();
        const double stop = kDoubleSupport + 2.0 * (lead - kDoubleSupport);
        RootPath path =
            walkPath([=](double f) { return g.v * (1.0 - ease(f, kDoubleSupport, stop)); },
                     constant(0.0), 60.0);
        StepPlan left;
        StepPlan right;
        Plant r0 = g.phase05Right(path, 0.0);
        r0.lift = kForever;
        right.add(r0);
        left.add(g.phase05Left(path, 0.0))
            .add({20.0, kForever, r0.position + glm::vec2(2.0f * kFootSide, 0.0f), 0.0f});
        auto b = std::make_shared<GaitBuilder>(m_rig, path, left, right);
        return [b](double f) { return b->pose(f); };
    }

    // ----- Crawling -----------------------------------------------------------------------

    static constexpr CrawlLimb kLimbs[4] = {CrawlLimb::HandLeft, CrawlLimb::HandRight,
                                            CrawlLimb::KneeLeft, CrawlLimb::KneeRight};

    CrawlBuilder crawlStill(CrawlBuilder::Extra extra = {}) const {
        const RootPath path = RootPath::still();
        std::array<StepPlan, 4> plans{StepPlan(0.06f, 0.0f), StepPlan(0.06f, 0.0f),
                                      StepPlan(0.04f, 0.0f), StepPlan(0.04f, 0.0f)};
        for (std::size_t i = 0; i < 4; ++i) {
            plans[i].add(
                standing(kForever, CrawlBuilder::restPosition(m_rig, path, 0.0, kLimbs[i])));
        }
        return CrawlBuilder(m_rig, path, plans, std::move(extra));
    }

    Pose crawlRest() const { return crawlStill().pose(0.0); }

    std::function<Pose(double)> crawlForward(int count) const {
        const double a = hold();
        const double b = count - hold() - 1.0;
        const float distance = 0.50f;
        const RootPath path(easedSpeed(distance, a, b), constant(0.0), constant(0.0), -2.0,
                            count + 2.0);
        const RootPath still = RootPath::still();
        std::array<StepPlan, 4> plans{StepPlan(0.06f, 0.0f), StepPlan(0.06f, 0.0f),
                                      StepPlan(0.04f, 0.0f), StepPlan(0.04f, 0.0f)};
        // Diagonal pairs: left hand with right knee, then right hand with left knee.
        const double swings[2][2][2] = {{{6, 16}, {28, 38}}, {{17, 27}, {39, 49}}};
        for (std::size_t i = 0; i < 4; ++i) {
            const int pair = (i == 0 || i == 3) ? 0 : 1;
            const glm::vec2 rest = CrawlBuilder::restPosition(m_rig, still, 0.0, kLimbs[i]);
            const auto& s = swings[pair];
            plans[i]
                .add(standing(s[0][0], rest))
                .add({s[0][1], s[1][0], rest + glm::vec2(0.0f, 0.5f * distance), 0.0f})
                .add({s[1][1], kForever, rest + glm::vec2(0.0f, distance), 0.0f});
        }
        auto c = std::make_shared<CrawlBuilder>(m_rig, path, plans);
        return [c](double f) { return c->pose(f); };
    }

    std::function<Pose(double)> crawlInPlace(int count) const {
        const double a = hold() - 1.0;
        const double b = count - hold();
        const RootPath still = RootPath::still();
        std::array<StepPlan, 4> plans{StepPlan(0.05f, 0.0f), StepPlan(0.05f, 0.0f),
                                      StepPlan(0.03f, 0.0f), StepPlan(0.03f, 0.0f)};
        const double swings[2][2] = {{5, 12}, {13, 20}};
        for (std::size_t i = 0; i < 4; ++i) {
            const int pair = (i == 0 || i == 3) ? 0 : 1;
            const glm::vec2 rest = CrawlBuilder::restPosition(m_rig, still, 0.0, kLimbs[i]);
            plans[i]
                .add(standing(swings[pair][0], rest))
                .add({swings[pair][1], kForever, rest, 0.0f});
        }
        // Rocks back and forth over the planted hands and knees.
        auto c =
            std::make_shared<CrawlBuilder>(m_rig, still, plans, [a, b](double f, BodyState& s) {
                const double e = bump(f, a, b);
                const double wave = std::sin(2.0 * kPi * (f - a) / (b - a));
                s.root.z += static_cast<float>(0.05 * e * wave);
                s.head_pitch += static_cast<float>(radians(10.0f) * e * wave);
            });
        return [c](double f) { return c->pose(f); };
    }

    // Cross-fades two motions with a weight, setting the blend on the ground.
    std::function<Pose(double)> crossFade(std::function<Pose(double)> from,
                                          std::function<Pose(double)> to, double a,
                                          double b) const {
        const PoseRig* rig = &m_rig;
        return [=](double f) {
            const double w = ease(f, a, b);
            if (w <= 0.0) {
                return from(f);
            }
            if (w >= 1.0) {
                return to(f);
            }
            return rig->grounded(blendPoses(from(f), to(f), static_cast<float>(w)));
        };
    }

    std::function<Pose(double)> walkToCrawl(std::shared_ptr<GaitBuilder> stop, int count) const {
        // Kneels forward over the feet: the crawl's ankles end where the feet stood.
        const float feet_z = static_cast<float>(m_gait.leftLead() * m_gait.v);
        const Placement at{{0.0f, feet_z + 0.44f}, 0.0f};
        const Pose crawl = placePose(at, crawlRest());
        return crossFade([stop](double f) { return stop->pose(f); },
                         [crawl](double) { return crawl; }, 14.0, count - 2.0 * hold());
    }

    std::function<Pose(double)> crawlToWalk(int count) const {
        const Gait& g = m_gait;
        const double e = count - hold();  // phase 0.5
        RootPath path =
            walkPath([g](double f) { return g.v * ease(f, 2.0, 20.0); }, constant(0.0), 60.0);
        StepPlan left;
        StepPlan right;
        const Plant l1 = g.phase05Left(path, e);
        left.add(standing(4.0, {kFootSide, 0.0f})).add(l1);
        right.add(standing(l1.land + kDoubleSupport, {-kFootSide, 0.0f}))
            .add(g.phase05Right(path, e));
        auto walk = std::make_shared<GaitBuilder>(m_rig, path, left, right);
        const Pose crawl = placePose({{0.0f, 0.35f}, 0.0f}, crawlRest());
        return crossFade([crawl](double) { return crawl; },
                         [walk](double f) { return walk->pose(f); }, hold() - 1.0, 18.0);
    }

    // ----- Acrobatics: keyframed angles ---------------------------------------------------

    struct Keys {
        Track root_z, pitch, yaw, hip, knee, shoulder, elbow, spine, head, flight;
    };

    // Angles (degrees) and root z (metres) from keys, set on the ground, then cross-faded with
    // the neutral stance over the first and last frames.
    std::function<Pose(double)> keyed(std::shared_ptr<Keys> k, int count, Placement end) const {
        const Pose start_pose = neutral();
        const Pose end_pose = placePose(end, start_pose);
        const PoseRig* rig = &m_rig;
        const double n = hold();
        return [=](double f) {
            BodyState s;
            s.root = {0.0f, 0.9f, static_cast<float>(k->root_z(f))};
            s.pitch = radians(static_cast<float>(k->pitch(f)));
            s.yaw = radians(static_cast<float>(k->yaw(f)));
            s.abdomen_pitch = s.chest_pitch = radians(static_cast<float>(k->spine(f))) * 0.5f;
            s.head_pitch = radians(static_cast<float>(k->head(f)));
            for (std::size_t side = 0; side < 2; ++side) {
                LimbGoal& leg = s.legs[side];
                leg.swing = radians(static_cast<float>(k->hip(f)));
                leg.bend = radians(static_cast<float>(k->knee(f)));
                leg.end_pitch = leg.swing - leg.bend;
                leg.spread = 0.0f;
                LimbGoal& arm = s.arms[side];
                arm.swing = radians(static_cast<float>(k->shoulder(f)));
                arm.bend = radians(static_cast<float>(k->elbow(f)));
                arm.spread = radians(5.0f);
            }
            const Pose body = rig->grounded(rig->build(s));
            const double in = ease(f, n - 1.0, n + 6.0);
            const double out = ease(f, count - n - 7.0, count - n);
            Pose p = body;
            if (in < 1.0) {
                p = blendPoses(start_pose, body, static_cast<float>(in));
            } else if (out > 0.0) {
                p = blendPoses(body, end_pose, static_cast<float>(out));
            }
            if (in <= 0.0 || out >= 1.0) {
                return p;
            }
            p = rig->grounded(p);
            p.root.y += static_cast<float>(k->flight(f));
            return p;
        };
    }

    // A back handspring: sit and swing the arms back (frame 14), reach back into a bridge with
    // the hands a metre behind the feet (24), kick over the hands (28-32), pike down onto the
    // feet 0.8 m past them (38) and stand. Something touches the ground in every frame, so
    // the ground path is the contacts' (anchorContacts): 2.08 m in all; the keyed travel
    // only ends the clip where they do.
    std::function<Pose(double)> handSpring(int count) const {
        const float travel = -2.05f;
        auto k = std::make_shared<Keys>(Keys{
            Track{{10, 0}, {24, -0.5}, {38, -1.4}, {51, travel}},
            Track{{10, 0},
                  {14, 12},
                  {19, -20},
                  {24, -80},
                  {28, -140},
                  {32, -190},
                  {36, -250},
                  {39, -275},
                  {44, -320},
                  {51, -360}},
            Track{{0, 0}},
            Track{{8, 6},
                  {14, 55},
                  {19, -10},
                  {24, -50},
                  {28, -20},
                  {32, 10},
                  {36, 100},
                  {39, 95},
                  {44, 60},
                  {51, 6}},
            Track{{8, 12},
                  {14, 95},
                  {19, 50},
                  {24, 90},
                  {28, 8},
                  {32, 8},
                  {36, 55},
                  {39, 65},
                  {44, 60},
                  {51, 12}},
            Track{{8, 0},
                  {13, -40},
                  {20, 150},
                  {24, 150},
                  {28, 180},
                  {32, 180},
                  {36, 130},
                  {39, 100},
                  {44, 40},
                  {51, 0}},
            Track{{8, 11}, {19, 5}, {36, 5}, {44, 15}, {51, 11}},
            Track{{10, 0},
                  {14, 20},
                  {19, -40},
                  {24, -70},
                  {28, -50},
                  {32, -10},
                  {36, 20},
                  {39, 20},
                  {44, 20},
                  {51, 0}},
            Track{{10, 0}, {19, -20}, {24, -35}, {30, -20}, {42, 15}, {51, 0}},
            Track{{0, 0}},
        });
        return keyed(k, count, {{0.0f, travel}, 0.0f});
    }

    std::function<Pose(double)> flipTurn(int count) const {
        // A jump with a quarter turn to the left in the air, then a landing and a settle.
        const double up = 52;
        const double down = 68;
        auto k = std::make_shared<Keys>(Keys{
            Track{{0, 0}},
            Track{{10, 0},
                  {36, 0},
                  {46, 18},
                  {up, 2},
                  {60, 8},
                  {down, 5},
                  {74, 20},
                  {90, 4},
                  {104, 0}},
            Track{{up - 2, 0}, {down + 2, 90}},
            Track{{10, 6},
                  {30, 10},
                  {46, 60},
                  {up, 2},
                  {60, 70},
                  {down, 20},
                  {74, 65},
                  {90, 15},
                  {104, 6}},
            Track{{10, 12},
                  {30, 20},
                  {46, 100},
                  {up, 2},
                  {60, 110},
                  {down, 30},
                  {74, 105},
                  {90, 25},
                  {104, 12}},
            Track{{10, 0},
                  {30, 15},
                  {43, -50},
                  {up, 165},
                  {60, 120},
                  {down, 40},
                  {74, 20},
                  {90, 5},
                  {104, 0}},
            Track{{10, 11}, {46, 15}, {up, 5}, {60, 60}, {down, 20}, {104, 11}},
            Track{{10, 0}, {46, 20}, {up, -8}, {60, 25}, {down, 5}, {74, 20}, {104, 0}},
            Track{{10, 0}, {46, 15}, {up, -10}, {60, 10}, {down, 0}, {74, 15}, {104, 0}},
            Track{{up, 0}, {(up + down) / 2, 0.42}, {down, 0}},
        });
        return keyed(k, count, {{0.0f, 0.0f}, 0.5f * kPi});
    }

    // ----- Knockout: keyframed angles, never planned --------------------------------------

    std::function<Pose(double)> collapse() const {
        auto c = std::make_shared<CollapseBuilder>(m_rig, neutral());
        return [c](double f) { return c->pose(f); };
    }

    // The pose the collapse ends in, held still: the collapse goes on into it seamlessly.
    std::function<Pose(double)> lie() const {
        const Pose lying = CollapseBuilder(m_rig, neutral()).lying();
        return [lying](double) { return lying; };
    }
};

}  // namespace

std::vector<Pose> clipFrames(int id, int frame_count, const SynthSettings& settings) {
    return Recipes(settings).frames(id, frame_count);
}

}  // namespace feint::motion::synth
