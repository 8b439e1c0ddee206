#include "ui/format.h"

#include "hexamill/common/format.h"
#include "hexamill/motion/trajectory.h"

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

QString limitText(const std::string &name)
{
    using motion::LimitKind;
    // The G-code word F stays F in every language.
    if (name == motion::limitName(LimitKind::Feed, 0))
        return QString::fromStdString(name);
    if (name == motion::limitName(LimitKind::Rapid, 0))
        return QCoreApplication::translate("hexamill::ui::Limit", "rapid rate",
                                           "speed bound by: G0");
    if (name == motion::limitName(LimitKind::MaxFeed, 0))
        return QCoreApplication::translate("hexamill::ui::Limit", "maximum feed",
                                           "speed bound by: the machine's maximum feed");
    if (name == motion::limitName(LimitKind::Unlimited, 0))
        return QCoreApplication::translate("hexamill::ui::Limit", "F (actuator limits ignored)",
                                           "speed bound by: the programmed feed, strict mode off");
    if (name == motion::limitName(LimitKind::None, 0))
        return QCoreApplication::translate("hexamill::ui::Limit", "none",
                                           "speed bound by: nothing");
    for (int leg = 0; leg < 6; ++leg) {
        if (name == motion::limitName(LimitKind::ActuatorSpeed, leg))
            return QCoreApplication::translate("hexamill::ui::Limit", "actuator %1 speed",
                                               "speed bound by: an actuator's velocity limit")
                .arg(leg + 1);
        if (name == motion::limitName(LimitKind::ActuatorAcceleration, leg))
            return QCoreApplication::translate("hexamill::ui::Limit", "actuator %1 acceleration",
                                               "speed bound by: an actuator's acceleration limit")
                .arg(leg + 1);
        if (name == motion::limitName(LimitKind::ActuatorJerk, leg))
            return QCoreApplication::translate("hexamill::ui::Limit", "actuator %1 jerk",
                                               "speed bound by: an actuator's jerk limit")
                .arg(leg + 1);
    }
    return QString::fromStdString(name);
}

} // namespace hexamill::ui
