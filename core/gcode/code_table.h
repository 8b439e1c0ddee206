#pragma once

#include "gcode/lexer.h"

#include <cstddef>
#include <cstdint>
#include <span>

namespace hexamill::gcode {

/// G-code modal groups (LinuxCNC numbering where it has one). At most one code of a group may
/// be on a line.
enum class Group : std::int8_t {
    None = -1, ///< no group: an M-code that is refused before its group matters
    NonModal,  ///< 0: G4 G10 G28 G30 G52 G53 G92
    Motion,    ///< 1: G0 G1 G2 G3 G5 ... G5.3 G80, canned cycles, probes (and unsupported motions)
    Plane,     ///< 2: G17 G18 G19
    Distance,  ///< 3: G90 G91
    ArcDistance, ///< 4: G90.1 G91.1
    FeedMode,    ///< 5: G93 G94
    Units,       ///< 6: G20 G21
    CutterComp,  ///< 7: G40
    ToolLength,  ///< 8: G43 G43.1 G49
    ReturnMode,  ///< 10: G98 G99
    CoordSystem, ///< 12: G54 ... G59.3
    PathMode,    ///< 13: G61 G61.1 G64
    SpindleMode, ///< 14: G97
    Other,       ///< lathe modes, rotation, polar (all unsupported)
};
inline constexpr std::size_t kGroupCount = 14;

/// M-code modal groups.
enum class MGroup : std::int8_t {
    None = -1,  ///< no group: refused (M98, M99)
    Stop,       ///< M0 M1 M2 M30
    Tool,       ///< M6 M61
    Spindle,    ///< M3 M4 M5
    Coolant,    ///< M7 M8 M9
    Override,   ///< M48 ... M53
    ModalState, ///< M70 ... M73
};
inline constexpr std::size_t kMGroupCount = 6;

constexpr std::size_t toIndex(Group group)
{
    return static_cast<std::size_t>(group);
}
constexpr std::size_t toIndex(MGroup group)
{
    return static_cast<std::size_t>(group);
}
static_assert(toIndex(Group::Other) + 1 == kGroupCount
                  && toIndex(MGroup::ModalState) + 1 == kMGroupCount,
              "the group counts must follow the last group");

/// What a code does when its line runs. For a refused code (CodeInfo::unsupported set) it names
/// what the code would have done, which decides what becomes unknown after its line.
enum class Action : std::uint8_t {
    None, ///< nothing that changes the path (G97, M7 ... M9, M48, ...)
    // Motion (group 1): the modal motion mode
    Rapid,        ///< G0
    Linear,       ///< G1
    ArcCW,        ///< G2
    ArcCCW,       ///< G3
    CancelMotion, ///< G80: no motion mode
    CannedCycle,  ///< G73 G74 G81 ... G89 (interpreter_cycles.cpp)
    Spline,       ///< G5 G5.1 G5.2 G5.3: `param` 0 ... 3 (interpreter_splines.cpp)
    OtherMotion,  ///< unsupported motions: where they leave the tool is not known
    Probe,        ///< G38.2 ... G38.5: a feed to the target (no probe: it never trips)
    // Modal settings
    Plane,            ///< G17 G18 G19: `param` is the Plane
    OtherPlane,       ///< G17.1 G18.1 G19.1 (UV, UW, VW): no arcs possible
    Units,            ///< G20 G21: `param` 1 inch, 0 mm
    Distance,         ///< G90 G91: `param` 1 incremental, 0 absolute
    ArcDistance,      ///< G90.1 G91.1: `param` 1 absolute centres, 0 incremental
    InverseTime,      ///< G93
    UnitsPerMinute,   ///< G94
    FeedPerRev,       ///< G95: the feed becomes unknown
    CompensationOff,  ///< G40
    CompensationOn,   ///< G41 G42: the path is not known until G40
    ToolLength,       ///< G43 [H]: the length of the tool in the table
    ToolLengthGiven,  ///< G43.1 Z: the length as written
    ToolLengthAdd,    ///< G43.2 H: another tool's length added to the one in effect
    ToolLengthCancel, ///< G49
    CoordSystem,      ///< G54 ... G59.3: `param` 0 ... 8
    PathMode,         ///< G61 G61.1 G64 [P Q]
    RetractMode,      ///< G98 G99: `param` 1 to the R plane (G99), 0 to the old level
    // Non-modal (group 0)
    Dwell,             ///< G4 P
    SetCoordSystem,    ///< G10 L2 / L20 P
    Home,              ///< G28 G30: `param` 28 or 30
    StoreHome,         ///< G28.1 G30.1: `param` 28 or 30
    MachineCoords,     ///< G53: this line's move is in machine coordinates
    LocalOffset,       ///< G52: the axis offset is the value
    AxisOffset,        ///< G92: the current point gets the value
    ResetAxisOffset,   ///< G92.1: clear and forget the saved offset
    SuspendAxisOffset, ///< G92.2: clear, keep the saved offset
    RestoreAxisOffset, ///< G92.3: back to the saved offset
    // M-codes
    Stop,            ///< M0, M1 (optional): `param` 0 or 1
    End,             ///< M2 M30: `param` 2 or 30
    Spindle,         ///< M3 M4 M5: `param` 3, 4 or 5
    ToolChange,      ///< M6
    SetTool,         ///< M61 Q: the tool in the spindle, without a change
    SaveModal,       ///< M70 (`param` 0), M73 (`param` 1: restored when the subroutine returns)
    InvalidateModal, ///< M71
    RestoreModal,    ///< M72
};

/// One G or M code: what the decoder needs to know about it.
struct CodeInfo
{
    char letter = 'G';        ///< 'G' or 'M'
    std::uint16_t tenths = 0; ///< the code in tenths (G59.1 -> 591, M30 -> 300)
    std::int8_t group = -1;   ///< Group (G) or MGroup (M) as its underlying value
    Action action = Action::None;
    std::int8_t param = 0;   ///< the action's argument (plane, coordinate system, M number)
    std::uint32_t takes = 0; ///< Block::bit mask of the words it uses (F S T N are always used)
    std::uint32_t needs = 0; ///< at least one of these words must be present (0: none)
    const char *unsupported = nullptr; ///< refused: what it is ("canned cycle, drilling")

    Group gGroup() const { return static_cast<Group>(group); }
    MGroup mGroup() const { return static_cast<MGroup>(group); }
    /// The code moves the axes itself: its axis words are not a motion (G10 G28 G30 G52 G92
    /// G43.1), so a motion code on the same line would fight over them.
    bool ownsAxes() const;
};

/// The code `G<tenths/10>.<tenths%10>` (letter 'G') or M..., or nullptr when there is no such
/// code. O(1): an index by tenths over the one table in code_table.cpp.
const CodeInfo *findCode(char letter, int tenths);

/// The G-code's entry; `tenths` must be one that decoded (a known code).
const CodeInfo &gCode(int tenths);

/// Every code of the table, in its order (the Help menu lists them from here).
std::span<const CodeInfo> allCodes();

} // namespace hexamill::gcode
