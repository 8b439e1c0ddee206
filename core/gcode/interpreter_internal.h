#pragma once

// Shared by the interpreter's source files (interpreter*.cpp) only.

#include "gcode/lexer.h"
#include "hexamill/common/units.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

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

/// Grows by a quarter, not by doubling: the command vector was reserved from the line count,
/// so it rarely fills up, and doubling would waste up to half of a big program's memory.
template<typename Vector>
void growGently(Vector &v)
{
    if (v.size() == v.capacity())
        v.reserve(v.capacity() + v.capacity() / 4 + 64);
}

} // namespace hexamill::gcode::interp
