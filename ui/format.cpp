#include "ui/format.h"

#include "hexamill/common/format.h"

#include <QCoreApplication>

#include <cmath>

namespace hexamill::ui {

QString formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0)
        return QStringLiteral("–");
    // Tenths below an hour, whole seconds passed from an hour on.
    return QString::fromStdString(hexamill::formatDuration(seconds, 1, 0));
}

QString machineStateText(control::MachineState state)
{
    using control::MachineState;
    switch (state) {
    case MachineState::Idle:
        return QCoreApplication::translate("hexamill::ui::MachineState", "IDLE");
    case MachineState::Running:
        return QCoreApplication::translate("hexamill::ui::MachineState", "RUNNING");
    case MachineState::Stepping:
        return QCoreApplication::translate("hexamill::ui::MachineState", "STEPPING",
                                           "single block: running to the end of the block");
    case MachineState::Holding:
        return QCoreApplication::translate("hexamill::ui::MachineState", "HOLDING",
                                           "feed hold: decelerating along the path");
    case MachineState::Held:
        return QCoreApplication::translate("hexamill::ui::MachineState", "HELD",
                                           "stopped on the path by feed hold, M0 or single block");
    case MachineState::Stopping:
        return QCoreApplication::translate("hexamill::ui::MachineState", "STOPPING");
    case MachineState::Alarm:
        return QCoreApplication::translate("hexamill::ui::MachineState", "ALARM");
    case MachineState::Finished:
        return QCoreApplication::translate("hexamill::ui::MachineState", "FINISHED");
    }
    return QString::fromLatin1(control::machineStateName(state)).toUpper();
}

} // namespace hexamill::ui
