#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

namespace hexamill::control {

/// A bounded single-producer, single-consumer queue without locks: the simulation thread
/// pushes samples, the GUI thread drains them in batches. Capacity is rounded up to a power of
/// two. One thread may call push(), one other thread pop(); neither blocks.
template<class T>
class SampleRing
{
public:
    explicit SampleRing(std::size_t capacity)
    {
        std::size_t c = 2;
        while (c < capacity)
            c <<= 1;
        m_mask = c - 1;
        m_slots = std::make_unique<T[]>(c);
    }

    std::size_t capacity() const { return m_mask + 1; }

    /// Producer: appends a copy; false (and nothing stored) when full.
    bool push(const T &value)
    {
        const std::size_t head = m_head.load(std::memory_order_relaxed);
        const std::size_t tail = m_tail.load(std::memory_order_acquire);
        if (head - tail > m_mask)
            return false;
        m_slots[head & m_mask] = value;
        m_head.store(head + 1, std::memory_order_release);
        return true;
    }

    /// Producer: free slots (a lower bound: the consumer may free more meanwhile).
    std::size_t freeSpace() const
    {
        return capacity()
               - (m_head.load(std::memory_order_relaxed) - m_tail.load(std::memory_order_acquire));
    }

    /// Consumer: moves up to `max` values to the end of `out`; returns how many.
    std::size_t pop(std::vector<T> &out, std::size_t max)
    {
        const std::size_t tail = m_tail.load(std::memory_order_relaxed);
        const std::size_t head = m_head.load(std::memory_order_acquire);
        const std::size_t n = std::min(head - tail, max);
        for (std::size_t k = 0; k < n; ++k)
            out.push_back(m_slots[(tail + k) & m_mask]);
        m_tail.store(tail + n, std::memory_order_release);
        return n;
    }

    /// Either side: values waiting (approximate while the other side works).
    std::size_t size() const
    {
        return m_head.load(std::memory_order_acquire) - m_tail.load(std::memory_order_acquire);
    }

private:
    std::unique_ptr<T[]> m_slots;
    std::size_t m_mask = 0;
    alignas(64) std::atomic<std::size_t> m_head{0}; ///< written by the producer
    alignas(64) std::atomic<std::size_t> m_tail{0}; ///< written by the consumer
};

} // namespace hexamill::control
