#include "world/MotionLogRecorder.h"

#include <iterator>

namespace feint::world {

void MotionLogRecorder::observe(const World& world) {
    for (const AvatarHandle handle : world.avatars()) {
        const Avatar* avatar = world.avatar(handle);
        if (avatar == nullptr || avatar->segments.empty()) {
            continue;
        }
        auto [it, added] = m_index.try_emplace({handle.index, handle.generation}, m_avatars.size());
        if (added) {
            m_avatars.push_back({m_run, static_cast<int>(m_avatars.size()), {}, {}});
        }
        std::vector<motion::MotionSegment>& kept = m_avatars[it->second].segments;
        // The queue's segments later than the last one kept are new, in order.
        auto from = avatar->segments.begin();
        if (!kept.empty()) {
            const double last = kept.back().start_time_s;
            while (from != avatar->segments.end() && from->start_time_s <= last) {
                ++from;
            }
        }
        kept.insert(kept.end(), from, avatar->segments.end());
    }
}

void MotionLogRecorder::moveInto(motion::MotionLog& log) {
    log.avatars.insert(log.avatars.end(), std::make_move_iterator(m_avatars.begin()),
                       std::make_move_iterator(m_avatars.end()));
    m_avatars.clear();
    m_index.clear();
}

}  // namespace feint::world
