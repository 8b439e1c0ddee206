#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/gcode/parser.h"

#include <string>
#include <string_view>
#include <vector>

namespace hexamill::gcode {

/// LinuxCNC's tool table files (`.tbl`): one tool per line, words separated by blanks in any
/// order and either case, `;` starts the tool's remark:
///
///     T1 P1 Z12.5 D6 ;6 mm end mill
///
/// T (tool number) and P (pocket) are integers, X Y Z A B C U V W are offsets, D the
/// diameter, I J (lathe angles) and Q (lathe orientation) numbers. HexaMill keeps Z as the
/// tool length, D and the remark; the other words are checked and dropped (a non-zero X Y A B
/// C U V W offset is a warning: HexaMill's tool offset is a length along the tool axis only).
/// Values are in the machine's length unit (`mmPerUnit` mm each: 1 for a metric machine, 25.4
/// for an inch one such as LinuxCNC's stand-alone `rs274`).
struct ToolTableFile
{
    ToolTable tools;
    /// Every problem, with the file, line and column. A line with an error is skipped as a
    /// whole (its tool is not in `tools`).
    std::vector<Diagnostic> diagnostics;

    bool hasErrors() const;
};

/// The stable diagnostic codes of tool table files.
namespace tool_table_code {
inline constexpr std::string_view kUnreadable = "tooltable.unreadable";
inline constexpr std::string_view kUnknownWord = "tooltable.unknown-word"; ///< not T P X..W D I J Q
inline constexpr std::string_view kBadNumber = "tooltable.bad-number";     ///< missing or malformed
inline constexpr std::string_view kNumberRange = "tooltable.number-range";
inline constexpr std::string_view kRepeatedWord = "tooltable.repeated-word";
inline constexpr std::string_view kMissingTool = "tooltable.missing-tool";     ///< no T word
inline constexpr std::string_view kDuplicateTool = "tooltable.duplicate-tool"; ///< T used before
inline constexpr std::string_view kMissingPocket = "tooltable.missing-pocket"; ///< warning
inline constexpr std::string_view kDuplicatePocket = "tooltable.duplicate-pocket"; ///< warning
inline constexpr std::string_view kIgnoredOffset = "tooltable.ignored-offset";     ///< warning
} // namespace tool_table_code

/// Reads the text of a `.tbl` file; `fileName` is used in the diagnostics. Never throws.
ToolTableFile parseToolTable(std::string_view text, const std::string &fileName,
                             double mmPerUnit = 1.0);

/// Reads a `.tbl` file; an unreadable file gives one file-level error.
ToolTableFile readToolTable(const std::string &path, double mmPerUnit = 1.0);

/// The `.tbl` text of `tools`, one line per tool in tool order: `T<n> P<n> Z<length>
/// D<diameter> ;<description>` (pocket = tool number; numbers in their shortest exact form, so
/// parseToolTable() gives back the same table when mmPerUnit is 1 and the descriptions have no
/// line breaks and no blanks at their ends).
std::string writeToolTable(const ToolTable &tools, double mmPerUnit = 1.0);

} // namespace hexamill::gcode
