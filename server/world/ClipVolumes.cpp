#include "world/ClipVolumes.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>

namespace feint::world {
namespace {

// Rounding margin of the bounds (metres): the bounds must contain the placed part boxes
// computed in floats, so early rejects never change a result.
constexpr float kMargin_m = 1e-3f;

// The smallest cylinder about the center of the xz box of a set of circles.
VerticalCylinder enclose(const std::vector<VerticalCylinder>& parts) {
    glm::vec2 lo(1e30f);
    glm::vec2 hi(-1e30f);
    VerticalCylinder out;
    out.y_min = 1e30f;
    out.y_max = -1e30f;
    for (const VerticalCylinder& c : parts) {
        lo = glm::min(lo, c.center - c.radius);
        hi = glm::max(hi, c.center + c.radius);
        out.y_min = std::min(out.y_min, c.y_min);
        out.y_max = std::max(out.y_max, c.y_max);
    }
    out.center = (lo + hi) * 0.5f;
    for (const VerticalCylinder& c : parts) {
        out.radius = std::max(out.radius, glm::length(c.center - out.center) + c.radius);
    }
    out.radius += kMargin_m;
    return out;
}

}  // namespace

ClipVolumes::ClipVolumes(const motion::MotionLibrary& library) : m_fps(library.fps()) {
    const motion::Skeleton& skeleton = library.skeleton();
    for (const motion::Clip& clip : library.clips()) {
        ClipData d;
        for (const motion::Pose& pose : clip.frames) {
            const motion::PartTransforms t = motion::forwardKinematics(skeleton, pose);
            std::array<OrientedBox, motion::kBodyPartCount> boxes{};
            std::vector<glm::vec2> corners;
            float y_min = 1e30f;
            float y_max = -1e30f;
            for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
                const motion::PartDefinition& def = skeleton.parts[p];
                const glm::mat3 r = glm::mat3_cast(t[p].rotation);
                OrientedBox& b = boxes[p];
                b.center = t[p].position + r * def.box_center;
                for (int a = 0; a < 3; ++a) {
                    b.half_axes[static_cast<std::size_t>(a)] = r[a] * def.box_half[a];
                }
                const glm::vec3 h =
                    glm::abs(b.half_axes[0]) + glm::abs(b.half_axes[1]) + glm::abs(b.half_axes[2]);
                y_min = std::min(y_min, b.center.y - h.y);
                y_max = std::max(y_max, b.center.y + h.y);
                // The part's axis-aligned bound under any yaw stays within the circle through
                // its oriented box's farthest corner (about the frame's center below).
                for (int sx = -1; sx <= 1; sx += 2) {
                    for (int sy = -1; sy <= 1; sy += 2) {
                        for (int sz = -1; sz <= 1; sz += 2) {
                            const glm::vec3 c = b.center + b.half_axes[0] * float(sx) +
                                                b.half_axes[1] * float(sy) +
                                                b.half_axes[2] * float(sz);
                            corners.emplace_back(c.x, c.z);
                        }
                    }
                }
            }
            glm::vec2 lo(1e30f);
            glm::vec2 hi(-1e30f);
            for (const glm::vec2& c : corners) {
                lo = glm::min(lo, c);
                hi = glm::max(hi, c);
            }
            VerticalCylinder cyl;
            cyl.center = (lo + hi) * 0.5f;
            for (const glm::vec2& c : corners) {
                cyl.radius = std::max(cyl.radius, glm::length(c - cyl.center));
            }
            cyl.radius += kMargin_m;
            cyl.y_min = y_min - kMargin_m;
            cyl.y_max = y_max + kMargin_m;
            d.frames.push_back(boxes);
            d.frame_bounds.push_back(cyl);
        }
        d.bound = enclose(d.frame_bounds);
        m_clips.push_back(std::move(d));
    }
}

void ClipVolumes::partBoxes(int clip, int frame, const motion::Placement& placement,
                            motion::PartBoxes& out) const {
    const auto& boxes = data(clip).frames[static_cast<std::size_t>(frame)];
    const motion::PlacementTransform transform(placement);
    for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
        out[p] = boxes[p].placedBound(transform);
    }
}

motion::Aabb ClipVolumes::frameBound(int clip, int frame,
                                     const motion::Placement& placement) const {
    return data(clip).frame_bounds[static_cast<std::size_t>(frame)].placedBound(placement);
}

motion::Aabb ClipVolumes::clipBound(int clip, const motion::Placement& placement, int frame_begin,
                                    int frame_end) const {
    const ClipData& d = data(clip);
    const int n = static_cast<int>(d.frames.size());
    frame_begin = std::clamp(frame_begin, 0, n);
    frame_end = std::clamp(frame_end, frame_begin, n);
    if (frame_begin == 0 && frame_end == n) {
        return d.bound.placedBound(placement);
    }
    motion::Aabb out = motion::Aabb::empty();
    for (int f = frame_begin; f < frame_end; ++f) {
        out.merge(d.frame_bounds[static_cast<std::size_t>(f)].placedBound(placement));
    }
    return out;
}

const OrientedBox& ClipVolumes::orientedBox(int clip, int frame, motion::BodyPart part) const {
    return data(clip).frames[static_cast<std::size_t>(frame)][motion::index(part)];
}

const VerticalCylinder& ClipVolumes::frameCylinder(int clip, int frame) const {
    return data(clip).frame_bounds[static_cast<std::size_t>(frame)];
}

const VerticalCylinder& ClipVolumes::clipCylinder(int clip) const {
    return data(clip).bound;
}

int ClipVolumes::frameCount(int clip) const {
    return static_cast<int>(data(clip).frames.size());
}

}  // namespace feint::world
