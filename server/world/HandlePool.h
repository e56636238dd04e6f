#pragma once

#include "world/Handle.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace feint::world {

/// Objects in slots of a capacity fixed at construction, reached by Handle. Slots are reused
/// lowest index first, so a run's layout depends only on its inputs (determinism).
template <typename T, typename Tag>
class HandlePool {
  public:
    using HandleType = Handle<Tag>;

    explicit HandlePool(std::size_t capacity) : m_slots(capacity) {}

    /// Stores a value; nullopt when every slot is taken (reported, not thrown).
    std::optional<HandleType> insert(T value) {
        for (std::size_t i = 0; i < m_slots.size(); ++i) {
            Slot& s = m_slots[i];
            if (!s.alive) {
                s.alive = true;
                s.value = std::move(value);
                ++m_size;
                return HandleType{static_cast<std::uint32_t>(i), s.generation};
            }
        }
        return std::nullopt;
    }

    /// The value of a live handle, or nullptr for a stale or invalid one.
    T* get(HandleType h) {
        if (h.index >= m_slots.size()) {
            return nullptr;
        }
        Slot& s = m_slots[h.index];
        return s.alive && s.generation == h.generation ? &s.value : nullptr;
    }
    const T* get(HandleType h) const { return const_cast<HandlePool*>(this)->get(h); }

    /// Removes the object of a live handle; false when the handle is stale.
    bool erase(HandleType h) {
        if (get(h) == nullptr) {
            return false;
        }
        Slot& s = m_slots[h.index];
        s.alive = false;
        s.value = T{};
        ++s.generation;
        --m_size;
        return true;
    }

    /// Handles of every live object, in slot order.
    std::vector<HandleType> handles() const {
        std::vector<HandleType> out;
        for (std::size_t i = 0; i < m_slots.size(); ++i) {
            if (m_slots[i].alive) {
                out.push_back({static_cast<std::uint32_t>(i), m_slots[i].generation});
            }
        }
        return out;
    }

    /// Live objects, and slots in all.
    std::size_t size() const { return m_size; }
    std::size_t capacity() const { return m_slots.size(); }

    /// Slot i's state, for hashing: alive, generation and value.
    bool aliveAt(std::size_t i) const { return m_slots[i].alive; }
    std::uint32_t generationAt(std::size_t i) const { return m_slots[i].generation; }
    const T& valueAt(std::size_t i) const { return m_slots[i].value; }

  private:
    struct Slot {
        T value{};
        std::uint32_t generation = 0;
        bool alive = false;
    };
    std::vector<Slot> m_slots;
    std::size_t m_size = 0;
};

}  // namespace feint::world
