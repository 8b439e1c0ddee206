#include "gcode/code_table.h"

#include "hexamill/gcode/program.h"

#include <array>

namespace hexamill::gcode {

namespace {

/// The Block::bit mask of the letters in `letters` ("IJKR").
constexpr std::uint32_t words(const char *letters)
{
    std::uint32_t mask = 0;
    for (const char *l = letters; *l; ++l)
        mask |= Block::bit(*l);
    return mask;
}

constexpr std::uint32_t kAxes = words("XYZABC");
constexpr std::uint32_t kArcWords = kAxes | words("IJKRP");
constexpr std::uint32_t kCycleWords = kAxes | words("RL");

using A = Action;
using G = Group;
using M = MGroup;

/// A code HexaMill runs: its group, action and argument, the words it takes and needs.
constexpr CodeInfo g(int tenths, Group group, Action action, int param = 0, std::uint32_t takes = 0,
                     std::uint32_t needs = 0)
{
    return {'G',
            static_cast<std::uint16_t>(tenths),
            static_cast<std::int8_t>(group),
            action,
            static_cast<std::int8_t>(param),
            takes,
            needs,
            nullptr};
}
constexpr CodeInfo m(int tenths, MGroup group, Action action, int param = 0,
                     std::uint32_t takes = 0, std::uint32_t needs = 0)
{
    return {'M',
            static_cast<std::uint16_t>(tenths),
            static_cast<std::int8_t>(group),
            action,
            static_cast<std::int8_t>(param),
            takes,
            needs,
            nullptr};
}
/// A code HexaMill knows but refuses (an error "unsupported: <what> (G81)" at its word).
constexpr CodeInfo refusedG(int tenths, Group group, Action action, const char *what)
{
    CodeInfo info = g(tenths, group, action);
    info.unsupported = what;
    return info;
}
constexpr CodeInfo refusedM(int tenths, const char *what)
{
    CodeInfo info = m(tenths, MGroup::None, Action::None);
    info.unsupported = what;
    return info;
}

// Every G and M code HexaMill knows, one line each. Adding a code: one line here, and its
// Action where the interpreter runs it. The order is free (the index below finds any code).
constexpr CodeInfo kCodes[] = {
    // Motion (group 1)
    g(0, G::Motion, A::Rapid, 0, kAxes),
    g(10, G::Motion, A::Linear, 0, kAxes),
    g(20, G::Motion, A::ArcCW, 0, kArcWords, words("IJKR")),
    g(30, G::Motion, A::ArcCCW, 0, kArcWords, words("IJKR")),
    g(800, G::Motion, A::CancelMotion),
    g(50, G::Motion, A::Spline, 0, kAxes | words("IJPQ"), kAxes),
    g(51, G::Motion, A::Spline, 1, kAxes | words("IJ"), kAxes),
    g(52, G::Motion, A::Spline, 2, kAxes | words("PL")),
    g(53, G::Motion, A::Spline, 3),
    refusedG(330, G::Motion, A::OtherMotion, "spindle-synchronized motion"),
    refusedG(331, G::Motion, A::OtherMotion, "spindle-synchronized motion"),
    g(382, G::Motion, A::Probe, 0, kAxes),
    g(383, G::Motion, A::Probe, 0, kAxes),
    g(384, G::Motion, A::Probe, 0, kAxes),
    g(385, G::Motion, A::Probe, 0, kAxes),
    refusedG(700, G::Motion, A::OtherMotion, "lathe cycles"),
    refusedG(710, G::Motion, A::OtherMotion, "lathe cycles"),
    refusedG(711, G::Motion, A::OtherMotion, "lathe cycles"),
    refusedG(720, G::Motion, A::OtherMotion, "lathe cycles"),
    refusedG(721, G::Motion, A::OtherMotion, "lathe cycles"),
    // Canned cycles: R L and the axes, and what each one uses besides
    g(730, G::Motion, A::CannedCycle, 0, kCycleWords | words("Q")),
    g(740, G::Motion, A::CannedCycle, 0, kCycleWords | words("P")),
    refusedG(760, G::Motion, A::OtherMotion,
             "lathe threading cycle, which needs a spindle-synchronised lathe"),
    g(810, G::Motion, A::CannedCycle, 0, kCycleWords),
    g(820, G::Motion, A::CannedCycle, 0, kCycleWords | words("P")),
    g(830, G::Motion, A::CannedCycle, 0, kCycleWords | words("Q")),
    g(840, G::Motion, A::CannedCycle, 0, kCycleWords | words("P")),
    refusedG(842, G::Motion, A::OtherMotion, "canned cycle, tapping"),
    g(850, G::Motion, A::CannedCycle, 0, kCycleWords),
    g(860, G::Motion, A::CannedCycle, 0, kCycleWords | words("P")),
    g(870, G::Motion, A::CannedCycle, 0, kCycleWords | words("IJK")),
    refusedG(880, G::Motion, A::OtherMotion,
             "canned cycle, boring with manual retract: the simulated machine has no operator "
             "to retract the tool by hand"),
    g(890, G::Motion, A::CannedCycle, 0, kCycleWords | words("P")),
    // Non-modal (group 0)
    g(40, G::NonModal, A::Dwell, 0, words("P"), words("P")),
    g(100, G::NonModal, A::SetCoordSystem, 0, kAxes | words("LPRIJQ"), words("L")),
    g(280, G::NonModal, A::Home, 28, kAxes),
    g(281, G::NonModal, A::StoreHome, 28),
    g(300, G::NonModal, A::Home, 30, kAxes),
    g(301, G::NonModal, A::StoreHome, 30),
    g(520, G::NonModal, A::LocalOffset, 0, kAxes, kAxes),
    g(530, G::NonModal, A::MachineCoords),
    g(920, G::NonModal, A::AxisOffset, 0, kAxes, kAxes),
    g(921, G::NonModal, A::ResetAxisOffset),
    g(922, G::NonModal, A::SuspendAxisOffset),
    g(923, G::NonModal, A::RestoreAxisOffset),
    // Plane (2)
    g(170, G::Plane, A::Plane, static_cast<int>(Plane::XY)),
    g(180, G::Plane, A::Plane, static_cast<int>(Plane::ZX)),
    g(190, G::Plane, A::Plane, static_cast<int>(Plane::YZ)),
    g(171, G::Plane, A::OtherPlane),
    g(181, G::Plane, A::OtherPlane),
    g(191, G::Plane, A::OtherPlane),
    // Distance (3), arc distance (4)
    g(900, G::Distance, A::Distance, 0),
    g(910, G::Distance, A::Distance, 1),
    g(901, G::ArcDistance, A::ArcDistance, 1),
    g(911, G::ArcDistance, A::ArcDistance, 0),
    // Feed mode (5), units (6)
    g(930, G::FeedMode, A::InverseTime),
    g(940, G::FeedMode, A::UnitsPerMinute),
    refusedG(950, G::FeedMode, A::FeedPerRev, "feed per revolution"),
    g(200, G::Units, A::Units, 1),
    g(210, G::Units, A::Units, 0),
    // Cutter compensation (7)
    g(400, G::CutterComp, A::CompensationOff),
    g(410, G::CutterComp, A::CompensationOn, 0, words("D")),
    g(411, G::CutterComp, A::CompensationOn, 0, words("DL")),
    g(420, G::CutterComp, A::CompensationOn, 0, words("D")),
    g(421, G::CutterComp, A::CompensationOn, 0, words("DL")),
    // Tool length (8)
    g(430, G::ToolLength, A::ToolLength, 0, words("H")),
    g(431, G::ToolLength, A::ToolLengthGiven, 0, kAxes | words("H"), words("Z")),
    g(432, G::ToolLength, A::ToolLengthAdd, 0, kAxes | words("H")),
    g(490, G::ToolLength, A::ToolLengthCancel, 0, words("H")),
    // Return mode (10)
    g(980, G::ReturnMode, A::RetractMode, 0),
    g(990, G::ReturnMode, A::RetractMode, 1),
    // Coordinate system (12)
    g(540, G::CoordSystem, A::CoordSystem, 0),
    g(550, G::CoordSystem, A::CoordSystem, 1),
    g(560, G::CoordSystem, A::CoordSystem, 2),
    g(570, G::CoordSystem, A::CoordSystem, 3),
    g(580, G::CoordSystem, A::CoordSystem, 4),
    g(590, G::CoordSystem, A::CoordSystem, 5),
    g(591, G::CoordSystem, A::CoordSystem, 6),
    g(592, G::CoordSystem, A::CoordSystem, 7),
    g(593, G::CoordSystem, A::CoordSystem, 8),
    // Path control (13), spindle mode (14)
    g(610, G::PathMode, A::PathMode),
    g(611, G::PathMode, A::PathMode),
    g(640, G::PathMode, A::PathMode, 0, words("PQ")),
    refusedG(960, G::SpindleMode, A::None, "constant surface speed"),
    g(970, G::SpindleMode, A::None),
    // Other (unsupported)
    refusedG(70, G::Other, A::None, "lathe diameter and radius modes"),
    refusedG(80, G::Other, A::None, "lathe diameter and radius modes"),
    refusedG(150, G::Other, A::None, "polar coordinates"),
    refusedG(160, G::Other, A::None, "polar coordinates"),
    refusedG(680, G::Other, A::None, "coordinate system rotation"),
    refusedG(690, G::Other, A::None, "coordinate system rotation"),

    // M-codes: stops and the end
    m(0, M::Stop, A::Stop, 0),
    m(10, M::Stop, A::Stop, 1),
    m(20, M::Stop, A::End, 2),
    m(300, M::Stop, A::End, 30),
    // Spindle, tool, coolant, overrides
    m(30, M::Spindle, A::Spindle, 3),
    m(40, M::Spindle, A::Spindle, 4),
    m(50, M::Spindle, A::Spindle, 5),
    m(60, M::Tool, A::ToolChange),
    m(610, M::Tool, A::SetTool, 0, words("Q"), words("Q")),
    m(70, M::Coolant, A::None),
    m(80, M::Coolant, A::None),
    m(90, M::Coolant, A::None),
    m(480, M::Override, A::None),
    m(490, M::Override, A::None),
    m(500, M::Override, A::None, 0, words("P")),
    m(510, M::Override, A::None, 0, words("P")),
    m(520, M::Override, A::None, 0, words("P")),
    m(530, M::Override, A::None, 0, words("P")),
    // Modal state
    m(700, M::ModalState, A::SaveModal, 0),
    m(710, M::ModalState, A::InvalidateModal),
    m(720, M::ModalState, A::RestoreModal),
    m(730, M::ModalState, A::SaveModal, 1),
    // Refused
    refusedM(980, "subprogram calls"),
    refusedM(990, "subprogram calls"),
};
constexpr std::size_t kCodeCount = sizeof kCodes / sizeof kCodes[0];

/// Codes in tenths below this are indexed (G0 ... G99.9, M0 ... M99.9).
constexpr std::size_t kIndexSize = 1000;
constexpr std::uint8_t kNone = 0xff;
static_assert(kCodeCount < kNone, "the index holds table positions as bytes");

/// Table position by tenths for one letter.
constexpr std::array<std::uint8_t, kIndexSize> makeIndex(char letter)
{
    std::array<std::uint8_t, kIndexSize> index{};
    for (auto &i : index)
        i = kNone;
    for (std::size_t i = 0; i < kCodeCount; ++i)
        if (kCodes[i].letter == letter)
            index[kCodes[i].tenths] = static_cast<std::uint8_t>(i);
    return index;
}

/// Each code once, indexable, and in a group of its letter unless refused.
constexpr bool tableIsSound()
{
    for (std::size_t i = 0; i < kCodeCount; ++i) {
        const CodeInfo &c = kCodes[i];
        if (c.tenths >= kIndexSize || (c.letter != 'G' && c.letter != 'M'))
            return false;
        if (c.group < 0 && !c.unsupported)
            return false;
        for (std::size_t j = i + 1; j < kCodeCount; ++j)
            if (kCodes[j].letter == c.letter && kCodes[j].tenths == c.tenths)
                return false;
    }
    return true;
}
static_assert(tableIsSound(), "a code is listed twice, or out of range, or without a group");

constexpr std::array<std::uint8_t, kIndexSize> kGIndex = makeIndex('G');
constexpr std::array<std::uint8_t, kIndexSize> kMIndex = makeIndex('M');

} // namespace

bool CodeInfo::ownsAxes() const
{
    return letter == 'G' && (gGroup() == Group::NonModal || gGroup() == Group::ToolLength)
           && (takes & kAxes) != 0;
}

std::span<const CodeInfo> allCodes()
{
    return kCodes;
}

const CodeInfo *findCode(char letter, int tenths)
{
    if (tenths < 0 || static_cast<std::size_t>(tenths) >= kIndexSize)
        return nullptr;
    const std::uint8_t i = (letter == 'G' ? kGIndex : kMIndex)[static_cast<std::size_t>(tenths)];
    return i == kNone ? nullptr : &kCodes[i];
}

const CodeInfo &gCode(int tenths)
{
    return *findCode('G', tenths);
}

} // namespace hexamill::gcode
