#pragma once

#include "hexamill/common/diagnostic.h"

#include <QColor>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace hexamill::ui {

/// The diagnostics on `line` of a list sorted by line (binary search), for the gutters and
/// tooltips of the program editor and the large-program view.
inline std::span<const Diagnostic> diagnosticsOnLine(const std::vector<Diagnostic> &sorted,
                                                     int line)
{
    const auto key = std::uint32_t(line);
    auto first = std::lower_bound(sorted.begin(), sorted.end(), key,
                                  [](const Diagnostic &d, std::uint32_t l) { return d.line < l; });
    auto last = std::upper_bound(first, sorted.end(), key,
                                 [](std::uint32_t l, const Diagnostic &d) { return l < d.line; });
    return {first, last};
}

/// The worst severity among the diagnostics on `line`, −1 for none.
inline int worstSeverityOnLine(const std::vector<Diagnostic> &sorted, int line)
{
    int worst = -1;
    for (const Diagnostic &d : diagnosticsOnLine(sorted, line))
        worst = std::max(worst, int(d.severity));
    return worst;
}

/// Marker and underline colour of a severity: errors red, warnings amber, notes blue.
inline QColor severityColor(int severity)
{
    return severity == int(Severity::Error)     ? QColor(0xd0, 0x30, 0x30)
           : severity == int(Severity::Warning) ? QColor(0xe0, 0x9a, 0x10)
                                                : QColor(0x50, 0x90, 0xd0);
}

} // namespace hexamill::ui
