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

SourceRun Program::runOf(std::size_t index) const
{
    if (runs.empty() || index < runs.front().firstCommand)
        return {};
    const auto it = std::upper_bound(
        runs.begin(), runs.end(), index,
        [](std::size_t i, const SourceRun &run) { return i < run.firstCommand; });
    return *(it - 1);
}

const std::string &Program::fileOf(std::size_t index) const
{
    const std::uint32_t file = runOf(index).file;
    return file < files.size() ? files[file] : fileName;
}

const ModalState &Program::modalAt(std::size_t index) const
{
    if (modal.empty())
        return endModal;
    const auto it = std::upper_bound(
        modal.begin(), modal.end(), index,
        [](std::size_t i, const ModalSpan &span) { return i < span.firstCommand; });
    return it == modal.begin() ? modal.front().state : (it - 1)->state;
}

} // namespace hexamill::gcode
