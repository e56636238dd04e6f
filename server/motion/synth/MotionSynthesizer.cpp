#include "motion/synth/MotionSynthesizer.h"

#include "motion/synth/ClipRecipes.h"

#include <array>
#include <vector>

namespace feint::motion::synth {
namespace {

struct GraphRow {
    int id;
    const char* name;
    int frames;
    std::vector<int> next;
    float preference;
    int inverse_of;
    bool knockout = false;
};

// Figure 6.1, names spelled as in the thesis ("Craw" is its word for crawl), then the knockout
// clips.
std::vector<GraphRow> figure61() {
    const std::vector<int> standing = {1, 6, 7, 13, 15, 19, 20, 21, 22};
    const std::vector<int> walking = {2, 5, 8, 9, 10};
    const std::vector<int> crawling = {11, 12, 14};
    return {
        {1, "Stop to Walk", 46, {2, 3, 8, 9, 10}, 1.0f, 0},
        {2, "Walk forward 1", 21, {3, 4}, 1.0f, 0},
        {3, "Walk forward 2", 26, walking, 1.0f, 0},
        {4, "Walk_forward1 to Stop", 42, standing, 1.0f, 0},
        {5, "Walk_forward2 to Stop", 47, standing, 1.0f, 0},
        {6, "Turn left in place", 54, standing, 0.9f, 0},
        {7, "Turn right in place", 44, standing, 0.9f, 0},
        {8, "Walk left 45", 47, walking, 0.9f, 0},
        {9, "Walk right 45", 50, walking, 0.9f, 0},
        {10, "Walk to Craw", 57, crawling, 0.8f, 0},
        {11, "Craw forward", 55, crawling, 0.9f, 0},
        {12, "Craw to Walk", 35, {3, 4}, 0.8f, 0},
        {13, "Stand", 20, standing, 0.8f, 0},
        {14, "Craw", 30, crawling, 0.6f, 0},
        {15, "Inverse of Walk_forward1 to Stop", 42, {16}, 0.8f, 4},
        {16, "Inverse of Walk_forward1", 21, {17, 18}, 0.8f, 2},
        {17, "Inverse of Walk_forward2", 26, {16}, 0.8f, 3},
        {18, "Inverse of Stop to Walk", 46, standing, 0.8f, 1},
        {19, "Walk sideway left", 40, standing, 0.8f, 0},
        {20, "Walk sideway right", 40, standing, 0.8f, 0},
        {21, "Hand spring back", 60, standing, 0.3f, 0},
        {22, "Flip turn 90", 128, standing, 0.3f, 0},
        // Not the thesis': played only when the avatar is knocked out, never planned.
        {23, "Collapse", 45, {24}, 0.1f, 0, true},
        {24, "Lie", 30, {24}, 0.1f, 0, true},
    };
}

}  // namespace

MotionLibrary synthesizeMotionLibrary(const SynthSettings& settings) {
    std::vector<Clip> clips;
    for (const GraphRow& row : figure61()) {
        Clip clip;
        clip.id = row.id;
        clip.name = row.name;
        clip.next = row.next;
        clip.preference = row.preference;
        clip.inverse_of = row.inverse_of;
        clip.knockout = row.knockout;
        if (row.inverse_of == 0) {
            clip.frames = clipFrames(row.id, row.frames, settings);
        } else {
            clip.frames.resize(static_cast<std::size_t>(row.frames));
        }
        clips.push_back(std::move(clip));
    }
    return MotionLibrary(settings.fps, settings.blend_frames, std::move(clips));
}

}  // namespace feint::motion::synth
