#pragma once

#include "hexamill/gcode/program.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill::gcode {

/// One entry of the tool table (stored beside the machine file; used by G43 H and M6).
struct ToolEntry
{
    double lengthMm = 0.0;   ///< added to the machine's tool offset C along the platform's z
    double diameterMm = 0.0; ///< cutter radius compensation (G41/G42 D) offsets by half of it
    std::string description;
};
using ToolTable = std::map<int, ToolEntry>;

struct ParseOptions
{
    std::string fileName; ///< used in diagnostics

    /// Where the machine is when the program starts (machine coordinates, mm and deg);
    /// usually the machine's home.
    Position start{0.0, 0.0, 500.0, 0.0, 0.0, 0.0};
    /// Target of G28/G30 (machine coordinates).
    Position home{0.0, 0.0, 500.0, 0.0, 0.0, 0.0};

    /// Origins of G54 ... G59, G59.1 ... G59.3 in machine coordinates (X Y Z [mm] A B C
    /// [deg]). Index 0 is G54, the active system at start. Real programs put their zero on
    /// the stock, so the operator usually sets this from outside (--work-offset).
    std::array<Position, 9> workOffsets{};

    /// The machine's tool offset C with no tool length applied [mm], and the tool table.
    Eigen::Vector3d baseToolOffset{0.0, 0.0, 150.0};
    ToolTable tools;
    /// M6 applies the new tool's length at once (like G43 with the new tool).
    bool toolLengthOnM6 = true;

    /// Honour the block delete character '/' (skip those blocks).
    bool blockDelete = true;
    /// Honour M1 optional stops.
    bool optionalStop = false;

    /// Folders searched, in order, for the file of `o<name> call` when the program does not
    /// define <name> itself: name.ngc in the program's own folder first, then these.
    std::vector<std::string> subroutinePath;
    /// Runaway programs are errors, not hangs: at most this many blocks executed (loops and
    /// calls count every pass), and calls nested at most this deep.
    std::uint64_t maxBlocks = 100'000'000;
    std::uint32_t maxCallDepth = 9; ///< LinuxCNC 2.9: the 10th nested call fails
    /// The modal state at the start (MDI: the state the last command left) and the feed rate
    /// in effect [mm/min] (0: none; under G93 the F word).
    ModalState modal;
    double feedMmPerMin = 0.0;
    /// Record Program::modal (the modal state of every command, for the operator's display).
    bool recordModal = false;
    /// Record Program::frames (one CanonFrame per command), for `hexamill interpret --canon`.
    bool recordFrames = false;

    std::size_t maxLineLength = 4096;   ///< longer lines are an error (and are skipped)
    std::size_t maxDiagnostics = 10000; ///< further diagnostics are counted, not stored

    /// Called every few thousand lines with the fraction of bytes read; return false to
    /// cancel (Program::cancelled is then set).
    std::function<bool(double fraction)> progress;
};

/// Parses and interprets a whole program text in one pass (ARCHITECTURE.md §4 dialect).
Program parseProgram(std::string_view text, const ParseOptions &options);

/// Reads a file (memory-mapped, never copied twice) and parses it. An unreadable file gives
/// a Program with one file-level error diagnostic.
Program parseFile(const std::string &path, const ParseOptions &options);

} // namespace hexamill::gcode
