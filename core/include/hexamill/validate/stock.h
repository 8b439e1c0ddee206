#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/gcode/program.h"
#include "hexamill/validate/workspace.h"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill::validate {

/// The raw material the program cuts: a box in work coordinates (the program's own X Y Z,
/// before the work offset) [mm]. The operator clamps it where the work offset puts it.
struct StockBox
{
    Eigen::Vector3d min = Eigen::Vector3d::Zero();
    Eigen::Vector3d max = Eigen::Vector3d::Zero();

    Eigen::Vector3d size() const { return max - min; }
    /// Every side longer than zero (and no NaN).
    bool valid() const { return (max - min).minCoeff() > 0.0; }
};

/// Where a stock definition comes from (the first that exists wins: operator, comment,
/// extents).
enum class StockSource : std::uint8_t {
    None,     ///< no stock (no feed moves, nothing given)
    Comment,  ///< a (STOCK ...) comment in the program
    Extents,  ///< the feed moves' extents
    Operator, ///< the operator's numbers (stored with the program)
};

/// The stock comment of a program (findStockComment()).
struct StockComment
{
    std::optional<StockBox> box; ///< the first usable STOCK comment, if any
    std::uint32_t line = 0;      ///< its line (0: none) and the column of its '('
    std::uint32_t column = 0;
    /// Problems with STOCK comments (warnings: a bad comment is ignored, never an error).
    std::vector<Diagnostic> diagnostics;
};

/// Finds the stock comment in a program's text. The form (case-insensitive; blanks, ':', ','
/// and '=' between words are ignored):
///
///     (STOCK X<x> Y<y> Z<z> W<width> L<length> H<height> [MM|IN])
///
/// X Y Z are the corner with the smallest coordinates (default X0 Y0 and Z = -H, so that the
/// top is at Z0), W L H the sizes along X, Y and Z. Instead of a size a second X, Y or Z
/// names the opposite corner: `(STOCK X0 Y0 Z-20 X100 Y80 Z0)`. Numbers are in `mmPerUnit`
/// mm (the program's units) unless the comment says MM or IN. The first usable comment
/// counts; a malformed one (bad number, unknown word, missing or non-positive size) is a
/// warning at its line and column and is ignored, and so is every later STOCK comment.
/// `fileName` names the file in the diagnostics.
StockComment findStockComment(std::string_view text, const std::string &fileName,
                              double mmPerUnit = 1.0);

/// Work coordinates → machine coordinates as the interpreter maps them for the program's
/// first move: machine = origin + Rz(rotation) · (work + local) (G54 ... G59.3 origin,
/// G10 L2 R rotation, G92/G52 offset; ARCHITECTURE.md §2, §4.2).
struct StockFrame
{
    Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< the coordinate system's origin [mm]
    Eigen::Vector3d local = Eigen::Vector3d::Zero();  ///< G92/G52 on top [mm]
    double rotationDeg = 0.0;                         ///< about Z, counter-clockwise [deg]

    Eigen::Vector3d toMachine(const Eigen::Vector3d &work) const;
    Eigen::Vector3d toWork(const Eigen::Vector3d &machine) const;
};

/// The frame of a modal state (ModalState::workOrigin, localOffset, rotationDeg).
StockFrame stockFrameOf(const gcode::ModalState &modal);
/// The frame of the program's first move (the end state's when it has none; needs
/// ParseOptions::recordModal for programs that change the frame before their first move).
StockFrame firstMoveFrame(const gcode::Program &program);

/// The stock a machinist expects from the program's cutting moves (G1 G2 G3; no G53, home or
/// probe moves), in work coordinates of `frame`:
/// - top: Z0 when the program cuts below Z0 (the CAM convention: zero on the stock's top);
///   otherwise the highest Z at which a feed move travels in X or Y;
/// - bottom: the lowest Z a feed move reaches (at least 1 mm below the top);
/// - X and Y: the feed moves' extents at or below the top (arcs by their true extremes; the
///   part of a move above the top is in the air), grown by the radius of the tool in the
///   spindle when `tools` gives its diameter.
/// nullopt when the program has no feed move below the top.
std::optional<StockBox> stockFromExtents(const gcode::Program &program, const StockFrame &frame,
                                         const gcode::ToolTable &tools = {});

/// The box in machine coordinates around the stock placed by `frame` (its 8 corners).
StockBox machineBounds(const StockBox &stock, const StockFrame &frame);

/// Warnings about where the stock sits (`line` and `column` name the STOCK comment; 0: the
/// whole file): below the table top (machine z < 0), and out of the machine's reach when
/// no point of its top face lies in `workspace` (skipped when the workspace is empty).
std::vector<Diagnostic> checkStock(const StockBox &stock, const StockFrame &frame,
                                   const Workspace &workspace, const std::string &fileName,
                                   std::uint32_t line = 0, std::uint32_t column = 0);

} // namespace hexamill::validate
