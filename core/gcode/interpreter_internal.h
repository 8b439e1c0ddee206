#pragma once

// Shared by the interpreter's source files (interpreter*.cpp) only.

#include "gcode/lexer.h"
#include "hexamill/common/units.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <sys/mman.h>

namespace hexamill::gcode::interp {

inline constexpr char kAxisLetters[6] = {'X', 'Y', 'Z', 'A', 'B', 'C'};
inline constexpr std::uint32_t kAxisWords = Block::bit('X') | Block::bit('Y') | Block::bit('Z')
                                            | Block::bit('A') | Block::bit('B') | Block::bit('C');
inline constexpr std::uint32_t kCentreWords = Block::bit('I') | Block::bit('J') | Block::bit('K');

// Sane bounds: nothing a real program needs comes close; anything beyond is garbage.
inline constexpr double kMaxLinearMm = 1e6;
inline constexpr double kMaxAngleDeg = 1e6;
inline constexpr double kMaxFeed = 1e7; ///< [mm/min] or [1/min]
inline constexpr double kMaxSpindleRpm = 1e6;
inline constexpr double kMaxOther = 1e6;

/// "G59.1" for 591.
inline std::string gName(int tenths)
{
    std::string s = cat("G", std::to_string(tenths / 10));
    if (tenths % 10)
        s += cat(".", std::to_string(tenths % 10));
    return s;
}

/// Bit i for each axis word present in a letter mask (X Y Z A B C -> bits 0-5).
inline std::uint8_t axisBits(std::uint32_t letters)
{
    std::uint8_t bits = 0;
    for (int i = 0; i < 6; ++i)
        if (letters & Block::bit(kAxisLetters[i]))
            bits = static_cast<std::uint8_t>(bits | (1u << i));
    return bits;
}

/// Byte offset of the first axis word of the line (0xffffffff: none).
inline std::uint32_t firstAxisOffset(const Block &b)
{
    std::uint32_t offset = 0xffffffffu;
    for (char l : kAxisLetters)
        if (b.has(l))
            offset = std::min(offset, b.offsetOf(l));
    return offset;
}

inline bool isWhole(double v)
{
    return v == std::floor(v);
}

/// Big command arrays are written once, front to back: with 4 KiB pages every 57 commands
/// take a page fault, which costs a third of the parse time (more in a VM). Transparent huge
/// pages (2 MiB) remove nearly all of them; without THP this is a harmless no-op.
inline void adviseHugePages(const void *data, std::size_t bytes)
{
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    if (bytes < 2 * kHuge)
        return;
    const auto first = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const auto last = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (last > first)
        ::madvise(reinterpret_cast<void *>(first), last - first, MADV_HUGEPAGE);
#else
    (void) data;
    (void) bytes;
#endif
}

/// Grows by a quarter once big, not by doubling: the command vector was reserved from the line
/// count, so it rarely fills up, and doubling would waste up to half of a big program's
/// memory. Small vectors double (a loop of the language makes commands no line count
/// foresees: growing by a quarter from a few thousand would copy them dozens of times).
template<typename Vector>
void growGently(Vector &v)
{
    if (v.size() == v.capacity()) {
        const std::size_t c = v.capacity();
        v.reserve(c < (std::size_t(1) << 20) ? 2 * c + 64 : c + c / 4);
        // (The copy already touched the front; the rest is fresh.)
        adviseHugePages(v.data(), v.capacity() * sizeof(v[0]));
    }
}

} // namespace hexamill::gcode::interp
