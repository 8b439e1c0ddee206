#include "hexamill/gcode/program.h"

#include <algorithm>

namespace hexamill::gcode {

bool Program::hasErrors() const
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic &d) { return d.severity == Severity::Error; });
}

std::size_t Program::motionCount() const
{
    return static_cast<std::size_t>(std::count_if(commands.begin(), commands.end(),
                                                  [](const Command &c) { return c.isMotion(); }));
}

} // namespace hexamill::gcode
