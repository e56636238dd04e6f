// The library's own rules for knockout clips: each refusal names the clip and the field.

#include "TinyLibrary.h"
#include "motion/MotionLibrary.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace feint::motion;

namespace {

/// The tiny clips and a third, "down", a knockout clip that loops.
std::vector<Clip> withKnockout() {
    std::vector<Clip> clips = test::tinyClips();
    Clip down = clips[1];
    down.id = 3;
    down.name = "down";
    down.next = {3};
    down.knockout = true;
    clips.push_back(down);
    return clips;
}

std::string refusal(std::vector<Clip> clips) {
    try {
        MotionLibrary(30.0f, 2, std::move(clips));
    } catch (const MotionLibraryError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("MotionLibrary: a knockout clip that only knockout clips follow is kept") {
    const MotionLibrary lib(30.0f, 2, withKnockout());
    CHECK_FALSE(lib.clip(1).knockout);
    CHECK_FALSE(lib.clip(2).knockout);
    CHECK(lib.clip(3).knockout);
    CHECK(lib.clip(3).next == std::vector<int>{3});
}

TEST_CASE("MotionLibrary: a knockout clip followed by another clip is refused") {
    std::vector<Clip> clips = withKnockout();
    clips[2].next = {3, 1};
    CHECK(refusal(clips) ==
          "clip 3 (down), field 'next': a knockout clip is followed only by knockout clips; "
          "clip 1 (one) is not one");
}

TEST_CASE("MotionLibrary: a clip followed by a knockout clip is refused") {
    std::vector<Clip> clips = withKnockout();
    clips[0].next = {2, 3};
    CHECK(refusal(clips) ==
          "clip 1 (one), field 'next': clip 3 (down) is a knockout clip: only the server starts "
          "one, and only a knockout clip may follow one");
}

TEST_CASE("MotionLibrary: a knockout clip going on into another clip is refused") {
    std::vector<Clip> clips = withKnockout();
    clips[2].next = {3, 1};
    clips[2].goes_on = 1;
    CHECK(refusal(clips) ==
          "clip 3 (down), field 'goes_on': a knockout clip goes on only into a knockout clip; "
          "clip 1 (one) is not one");
    // Nor may another clip go on into a knockout clip.
    clips = withKnockout();
    clips[0].next = {2, 3};
    clips[0].goes_on = 3;
    CHECK(refusal(clips) ==
          "clip 1 (one), field 'goes_on': clip 3 (down) is a knockout clip: only a knockout clip "
          "goes on into one");
}
