#include "ui/modal_state_bar.h"

#include "hexamill/common/units.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

namespace {

QString gCode(int tenths)
{
    return tenths % 10 == 0 ? QStringLiteral("G%1").arg(tenths / 10)
                            : QStringLiteral("G%1.%2").arg(tenths / 10).arg(tenths % 10);
}

QString coordinateSystem(int index)
{
    // G54 ... G59, then G59.1 ... G59.3.
    return index <= 5 ? QStringLiteral("G%1").arg(54 + index)
                      : QStringLiteral("G59.%1").arg(index - 5);
}

} // namespace

ModalStateBar::ModalStateBar(QWidget *parent)
    : QWidget(parent)
    , m_codes(new QLabel(this))
    , m_values(new QLabel(this))
    , m_progress(new QProgressBar(this))
{
    setObjectName(QStringLiteral("ModalStateBar"));
    m_codes->setObjectName(QStringLiteral("modalCodes"));
    m_codes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont mono(QStringLiteral("monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    mono.setBold(true);
    m_codes->setFont(mono);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(true);
    m_progress->setMaximumWidth(160);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    layout->addWidget(m_codes);
    layout->addSpacing(12);
    layout->addWidget(m_values, 1);
    layout->addWidget(m_progress);
    showValues();
}

QString ModalStateBar::codesText(const gcode::ModalState &m)
{
    QStringList c;
    c << (m.motion >= 0 ? gCode(m.motion) : QStringLiteral("G80"));
    c << QStringLiteral("G%1").arg(17 + int(m.plane));
    c << (m.inch ? QStringLiteral("G20") : QStringLiteral("G21"));
    c << (m.incremental ? QStringLiteral("G91") : QStringLiteral("G90"));
    c << (m.inverseTime ? QStringLiteral("G93") : QStringLiteral("G94"));
    c << coordinateSystem(m.coordSystem);
    c << gCode(m.toolLength);
    QString path = gCode(m.pathMode);
    if (m.pathMode == 640 && m.pathToleranceMm >= 0.0)
        path += QStringLiteral(" P%1").arg(
            m.inch ? m.pathToleranceMm / kMmPerInch : m.pathToleranceMm, 0, 'g', 4);
    c << path;
    c << (m.arcAbsolute ? QStringLiteral("G90.1") : QStringLiteral("G91.1"));
    return c.join(QLatin1Char(' '));
}

void ModalStateBar::setModal(const gcode::ModalState &modal, double programmedFeedMmPerMin,
                             bool rapid)
{
    m_modal = modal;
    m_programmed = programmedFeedMmPerMin;
    m_rapid = rapid;
    showValues();
}

void ModalStateBar::setActualFeed(double mmPerMin)
{
    m_actual = mmPerMin;
    showValues();
}

void ModalStateBar::setProgress(std::uint32_t line, std::uint32_t lines, double fraction,
                                const QString &what)
{
    m_line = line;
    m_lines = lines;
    m_fraction = fraction;
    m_what = what;
    showValues();
}

void ModalStateBar::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        showValues();
    QWidget::changeEvent(event);
}

void ModalStateBar::showValues()
{
    m_codes->setText(codesText(m_modal));
    // Feeds in the program's units, as it writes them.
    const bool inch = m_modal.inch;
    const double unit = inch ? kMmPerInch : 1.0;
    const QString perMin = inch ? tr("in/min") : tr("mm/min");
    const auto feed
        = [&](double mmPerMin) { return QString::number(mmPerMin / unit, 'f', inch ? 2 : 0); };
    QStringList v;
    QString f;
    if (m_rapid)
        f = tr("F rapid", "the move executing is a rapid (G0)");
    else if (m_programmed > 0.0)
        f = m_modal.inverseTime ? tr("F %1 (inverse time)").arg(m_programmed, 0, 'g', 4)
                                : tr("F %1 %2").arg(feed(m_programmed), perMin);
    else
        f = tr("F –", "no feed rate");
    if (m_actual >= 0.0)
        f += QStringLiteral(" · ")
             + tr("actual %1 %2", "the tool tip's speed now").arg(feed(m_actual), perMin);
    v << f;
    const QString rpm = QString::number(m_modal.spindleRpm, 'f', 0);
    switch (m_modal.spindle) {
    case 3:
        v << tr("S %1 M3 (clockwise)").arg(rpm);
        break;
    case 4:
        v << tr("S %1 M4 (counter-clockwise)").arg(rpm);
        break;
    default:
        v << tr("S %1 M5 (off)").arg(rpm);
        break;
    }
    v << (m_modal.tool > 0 ? tr("Tool T%1").arg(m_modal.tool) : tr("No tool", "in the spindle"));
    if (!m_what.isEmpty())
        v << m_what;
    else if (m_lines > 0 && m_line > 0)
        v << tr("Line %1 of %2").arg(m_line).arg(m_lines);
    m_values->setText(v.join(QStringLiteral("   ")));
    m_progress->setVisible(m_fraction >= 0.0);
    if (m_fraction >= 0.0) {
        m_progress->setValue(int(std::lround(std::clamp(m_fraction, 0.0, 1.0) * 1000)));
        m_progress->setFormat(
            QStringLiteral("%1 %").arg(std::clamp(m_fraction, 0.0, 1.0) * 100.0, 0, 'f', 0));
    }
}

QString ModalStateBar::codes() const
{
    return m_codes->text();
}

QString ModalStateBar::values() const
{
    return m_values->text();
}

} // namespace hexamill::ui
