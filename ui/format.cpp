#include "ui/format.h"

#include "hexamill/common/format.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

QString formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0)
        return QStringLiteral("–");
    // Tenths below an hour, whole seconds passed from an hour on.
    return QString::fromStdString(hexamill::formatDuration(seconds, 1, 0));
}

QString formatFixed(double value, int decimals)
{
    const double half = 0.5 * std::pow(10.0, -decimals);
    if (std::abs(value) < half)
        value = 0.0; // (also -0.0 itself)
    return QString::number(value, 'f', decimals);
}

QString coordSystemName(int system)
{
    if (system >= 6 && system < 9)
        return QStringLiteral("G59.%1").arg(system - 5);
    return QStringLiteral("G%1").arg(54 + std::clamp(system, 0, 5));
}

QString workOffsetText(const std::array<double, 6> &offset, int system, bool g92)
{
    static const char *const axes[6] = {"X", "Y", "Z", "A", "B", "C"};
    QStringList parts;
    if (system != 0 || g92)
        parts << coordSystemName(system) + (g92 ? QStringLiteral(" + G92") : QString());
    const qsizetype named = parts.size();
    for (std::size_t i = 0; i < offset.size(); ++i)
        if (formatFixed(offset[i], 3) != QLatin1String("0.000"))
            parts << QLatin1String(axes[i])
                         + QString::number(offset[i], 'f', 3)
                               .remove(QRegularExpression(QStringLiteral("\\.?0+$")));
    if (parts.isEmpty())
        return QCoreApplication::translate("hexamill::ui::WorkOffset", "Work offset none",
                                           "status bar: no work offset applies");
    if (parts.size() == named)
        return QCoreApplication::translate("hexamill::ui::WorkOffset", "Work offset %1 none",
                                           "status bar: %1 = G55, its offset is zero")
            .arg(parts.join(QLatin1Char(' ')));
    return QCoreApplication::translate("hexamill::ui::WorkOffset", "Work offset %1",
                                       "status bar: %1 = the offset's axes, X10 Z-5")
        .arg(parts.join(QLatin1Char(' ')));
}

QString workOffsetText(const std::array<double, 6> &offset)
{
    return workOffsetText(offset, 0, false);
}

QString runStateText(control::MachineState state, bool aborted, bool frozen)
{
    QString text = state == control::MachineState::Finished && aborted
                       ? QCoreApplication::translate("hexamill::ui::MachineState", "STOPPED",
                                                     "the program was ended by Stop")
                       : machineStateText(state);
    if (frozen)
        text = QCoreApplication::translate("hexamill::ui::MachineState", "%1 (paused)",
                                           "machine state while the simulation is paused")
                   .arg(text);
    return text;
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
        return QCoreApplication::translate("hexamill::ui::MachineState", "FEED HOLD",
                                           "feed hold: decelerating along the path");
    case MachineState::Held:
        return QCoreApplication::translate("hexamill::ui::MachineState", "HELD",
                                           "stopped on the path by feed hold, M0 or single block");
    case MachineState::Stopping:
        return QCoreApplication::translate("hexamill::ui::MachineState", "STOPPING");
    case MachineState::Alarm:
        return QCoreApplication::translate("hexamill::ui::MachineState", "ALARM");
    case MachineState::Finished:
        return QCoreApplication::translate("hexamill::ui::MachineState", "FINISHED",
                                           "the program ran to its end");
    }
    return QString::fromLatin1(control::machineStateName(state)).toUpper();
}

} // namespace hexamill::ui
