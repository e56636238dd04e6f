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

// The box in the clip's own frame from corner lo to corner hi, grown by the margin.
LocalBox localBox(const glm::vec3& lo, const glm::vec3& hi) {
    return {(lo + hi) * 0.5f, (hi - lo) * 0.5f + kMargin_m};
}

// The local box around a set of local boxes (given by their corners).
struct LocalExtent {
    glm::vec3 lo{1e30f};
    glm::vec3 hi{-1e30f};
    void merge(const glm::vec3& l, const glm::vec3& h) {
        lo = glm::min(lo, l);
        hi = glm::max(hi, h);
    }
};

}  // namespace

ClipVolumes::ClipVolumes(const motion::MotionLibrary& library) : m_fps(library.fps()) {
    const motion::Skeleton& skeleton = library.skeleton();
    for (const motion::Clip& clip : library.clips()) {
        ClipData d;
        std::vector<LocalExtent> frame_extents;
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
            FrameParts parts;
            for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
                parts.cx[p] = boxes[p].center.x;
                parts.cy[p] = boxes[p].center.y;
                parts.cz[p] = boxes[p].center.z;
                for (std::size_t a = 0; a < 3; ++a) {
                    parts.ax[a][p] = boxes[p].half_axes[a].x;
                    parts.ay[a][p] = boxes[p].half_axes[a].y;
                    parts.az[a][p] = boxes[p].half_axes[a].z;
                }
            }
            // The frame's box in the clip's frame: every part's corners (x, z), its heights.
            LocalExtent extent;
            extent.merge({lo.x, y_min, lo.y}, {hi.x, y_max, hi.y});
            frame_extents.push_back(extent);
            d.frames.push_back(boxes);
            d.frame_parts.push_back(parts);
            d.frame_bounds.push_back(cyl);
            d.frame_boxes.push_back(localBox(extent.lo, extent.hi));
        }
        LocalExtent whole;
        for (std::size_t f = 0; f < frame_extents.size(); f += kChunkFrames) {
            LocalExtent chunk;
            for (std::size_t g = f; g < std::min(frame_extents.size(), f + kChunkFrames); ++g) {
                chunk.merge(frame_extents[g].lo, frame_extents[g].hi);
            }
            d.chunk_boxes.push_back(localBox(chunk.lo, chunk.hi));
            whole.merge(chunk.lo, chunk.hi);
        }
        d.clip_box = localBox(whole.lo, whole.hi);
        d.bound = enclose(d.frame_bounds);
        m_clips.push_back(std::move(d));
    }
}

void ClipVolumes::partBoxes(int clip, int frame, const motion::Placement& placement,
                            motion::PartBoxes& out) const {
    partBoxes(clip, frame, motion::PlacementTransform(placement), out);
}

motion::Aabb ClipVolumes::frameBound(int clip, int frame,
                                     const motion::Placement& placement) const {
    return frameBound(clip, frame, motion::PlacementTransform(placement));
}

motion::Aabb ClipVolumes::clipBound(int clip, const motion::Placement& placement, int frame_begin,
                                    int frame_end) const {
    return clipBound(clip, motion::PlacementTransform(placement), frame_begin, frame_end);
}

void ClipVolumes::partBoxes(int clip, int frame, const motion::PlacementTransform& placement,
                            motion::PartBoxes& out) const {
    const auto& boxes = data(clip).frames[static_cast<std::size_t>(frame)];
    for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
        out[p] = boxes[p].placedBound(placement);
    }
}

void ClipVolumes::placedParts(int clip, int frame, const motion::PlacementTransform& placement,
                              PlacedParts& __restrict out) const {
    // OrientedBox::placedBound for every part, operation for operation (the same floats); `out`
    // is never the volumes' own data (__restrict), so the loop runs four parts at a time.
    const FrameParts& fp = data(clip).frame_parts[static_cast<std::size_t>(frame)];
    const float c = placement.c;
    const float s = placement.s;
    const float px = placement.position.x;
    const float pz = placement.position.y;
    for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
        const float x = c * fp.cx[p] + s * fp.cz[p] + px;
        const float y = fp.cy[p];
        const float z = -s * fp.cx[p] + c * fp.cz[p] + pz;
        // The half extents: the three rotated half axes' absolute values summed in order.
        const float hx = std::fabs(c * fp.ax[0][p] + s * fp.az[0][p]) +
                         std::fabs(c * fp.ax[1][p] + s * fp.az[1][p]) +
                         std::fabs(c * fp.ax[2][p] + s * fp.az[2][p]);
        const float hy = std::fabs(fp.ay[0][p]) + std::fabs(fp.ay[1][p]) + std::fabs(fp.ay[2][p]);
        const float hz = std::fabs(-s * fp.ax[0][p] + c * fp.az[0][p]) +
                         std::fabs(-s * fp.ax[1][p] + c * fp.az[1][p]) +
                         std::fabs(-s * fp.ax[2][p] + c * fp.az[2][p]);
        out.min_x[p] = x - hx;
        out.min_y[p] = y - hy;
        out.min_z[p] = z - hz;
        out.max_x[p] = x + hx;
        out.max_y[p] = y + hy;
        out.max_z[p] = z + hz;
    }
}

motion::Aabb ClipVolumes::frameBound(int clip, int frame,
                                     const motion::PlacementTransform& placement) const {
    return data(clip).frame_bounds[static_cast<std::size_t>(frame)].placedBound(placement);
}

motion::Aabb ClipVolumes::clipBound(int clip, const motion::PlacementTransform& placement,
                                    int frame_begin, int frame_end) const {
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

motion::Aabb ClipVolumes::clipBox(int clip, const motion::PlacementTransform& placement,
                                  int frame_begin, int frame_end) const {
    const ClipData& d = data(clip);
    const int n = static_cast<int>(d.frames.size());
    frame_begin = std::clamp(frame_begin, 0, n);
    frame_end = std::clamp(frame_end, frame_begin, n);
    if (frame_begin == 0 && frame_end == n) {
        return d.clip_box.placedBound(placement);
    }
    motion::Aabb out = motion::Aabb::empty();
    for (int f = frame_begin; f < frame_end; ++f) {
        out.merge(d.frame_boxes[static_cast<std::size_t>(f)].placedBound(placement));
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
