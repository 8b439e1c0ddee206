#include "ui/dro_panel.h"

#include "hexamill/common/units.h"
#include "hexamill/motion/segment.h"
#include "ui/format.h"

#include <QButtonGroup>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QFontDatabase>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSettings>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

LegBar::LegBar(QWidget *parent)
    : QWidget(parent)
{
    setMinimumHeight(14);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void LegBar::setRange(double minMm, double maxMm)
{
    m_min = minMm;
    m_max = std::max(maxMm, minMm + 1e-9);
    update();
}

void LegBar::setLength(double mm)
{
    if (mm == m_length)
        return;
    m_length = mm;
    update();
}

QSize LegBar::sizeHint() const
{
    return {120, 14};
}

void LegBar::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = QRectF(rect()).adjusted(0.5, 2.5, -0.5, -2.5);
    p.setPen(palette().color(QPalette::Mid));
    p.setBrush(palette().color(QPalette::Base));
    p.drawRoundedRect(r, 3, 3);
    const double f = std::clamp((m_length - m_min) / (m_max - m_min), 0.0, 1.0);
    const double edge = std::min(f, 1.0 - f);
    const QColor c = (m_length <= m_min || m_length >= m_max) ? QColor(0xd0, 0x30, 0x30)
                     : edge < 0.1                             ? QColor(0xe0, 0x9a, 0x10)
                                                              : QColor(0x3a, 0x9a, 0x4a);
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawRoundedRect(QRectF(r.left(), r.top(), r.width() * f, r.height()), 3, 3);
}

namespace {

QLabel *valueLabel(QWidget *parent)
{
    auto *l = new QLabel(QStringLiteral("–"), parent);
    QFont f = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    f.setPointSizeF(f.pointSizeF() * 1.15);
    l->setFont(f);
    l->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    l->setMinimumWidth(l->fontMetrics().horizontalAdvance(QStringLiteral("-0000.000")));
    return l;
}

} // namespace

WorkFrame WorkFrame::of(const gcode::ModalState &modal)
{
    WorkFrame f;
    f.origin = modal.workOrigin;
    f.local = modal.localOffset;
    f.rotationDeg = modal.rotationDeg;
    f.system = modal.coordSystem;
    return f;
}

bool WorkFrame::g92() const
{
    return std::any_of(local.begin(), local.end(), [](double v) { return v != 0.0; });
}

gcode::Position WorkFrame::toWork(const gcode::Position &machine) const
{
    gcode::Position w{};
    for (std::size_t k = 0; k < 6; ++k)
        w[k] = machine[k] - origin[k] - local[k];
    if (rotationDeg != 0.0) {
        const double dx = machine[0] - origin[0], dy = machine[1] - origin[1];
        const double a = -degToRad(rotationDeg);
        w[0] = std::cos(a) * dx - std::sin(a) * dy - local[0];
        w[1] = std::sin(a) * dx + std::cos(a) * dy - local[1];
    }
    return w;
}

QString WorkFrame::name() const
{
    return coordSystemName(system) + (g92() ? QStringLiteral(" + G92") : QString());
}

DroPanel::DroPanel(QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    m_state = new QLabel(this);
    QFont big = m_state->font();
    big.setPointSizeF(big.pointSizeF() * 1.4);
    big.setBold(true);
    m_state->setFont(big);
    m_state->setAlignment(Qt::AlignCenter);
    m_state->setAutoFillBackground(true);
    layout->addWidget(m_state);

    layout->addWidget(buildAxesBox());
    layout->addWidget(buildLegsBox());
    layout->addWidget(buildRunBox());
    layout->addStretch(1);
    retranslate();
}

QGroupBox *DroPanel::buildAxesBox()
{
    m_axesBox = new QGroupBox(this);
    auto *g = new QGridLayout(m_axesBox);
    // The toggle and the coordinate system in effect, above the columns.
    auto *bar = new QHBoxLayout;
    m_workButton = new QToolButton(m_axesBox);
    m_machineButton = new QToolButton(m_axesBox);
    auto *group = new QButtonGroup(m_axesBox);
    for (QToolButton *b : {m_workButton, m_machineButton}) {
        b->setCheckable(true);
        b->setAutoRaise(false);
        group->addButton(b);
        bar->addWidget(b);
    }
    m_workButton->setObjectName(QStringLiteral("DroWork"));
    m_machineButton->setObjectName(QStringLiteral("DroMachine"));
    m_system = new QLabel(m_axesBox);
    m_system->setObjectName(QStringLiteral("DroSystem"));
    QFont sf = m_system->font();
    sf.setBold(true);
    m_system->setFont(sf);
    m_system->setText(m_frame.name());
    bar->addStretch(1);
    bar->addWidget(m_system);
    g->addLayout(bar, 0, 0, 1, 4);
    m_work = QSettings().value(QStringLiteral("dro/workCoordinates"), true).toBool();
    (m_work ? m_workButton : m_machineButton)->setChecked(true);
    connect(m_workButton, &QToolButton::toggled, this, [this](bool on) { setWorkCoordinates(on); });

    m_commandedHeader = new QLabel(m_axesBox);
    m_actualHeader = new QLabel(m_axesBox);
    m_toGoHeader = new QLabel(m_axesBox);
    g->addWidget(m_commandedHeader, 1, 1, Qt::AlignRight);
    g->addWidget(m_actualHeader, 1, 2, Qt::AlignRight);
    g->addWidget(m_toGoHeader, 1, 3, Qt::AlignRight);
    const char *names[6] = {"X", "Y", "Z", "A", "B", "C"}; // G-code axis words: not translated
    for (int i = 0; i < 6; ++i) {
        auto *n = new QLabel(QString::fromLatin1(names[i]), m_axesBox);
        QFont bf = n->font();
        bf.setBold(true);
        n->setFont(bf);
        g->addWidget(n, i + 2, 0);
        m_commanded[i] = valueLabel(m_axesBox);
        m_actual[i] = valueLabel(m_axesBox);
        m_toGo[i] = valueLabel(m_axesBox);
        g->addWidget(m_commanded[i], i + 2, 1);
        g->addWidget(m_actual[i], i + 2, 2);
        g->addWidget(m_toGo[i], i + 2, 3);
    }

    return m_axesBox;
}

QGroupBox *DroPanel::buildLegsBox()
{
    m_legsBox = new QGroupBox(this);
    auto *lg = new QGridLayout(m_legsBox);
    m_strokeHeader = new QLabel(m_legsBox);
    m_lengthHeader = new QLabel(m_legsBox);
    m_rateHeader = new QLabel(m_legsBox);
    lg->addWidget(m_strokeHeader, 0, 1);
    lg->addWidget(m_lengthHeader, 0, 2, Qt::AlignRight);
    lg->addWidget(m_rateHeader, 0, 3, Qt::AlignRight);
    for (int i = 0; i < 6; ++i) {
        lg->addWidget(new QLabel(QString::number(i + 1), m_legsBox), i + 1, 0);
        m_legBars[i] = new LegBar(m_legsBox);
        lg->addWidget(m_legBars[i], i + 1, 1);
        m_legLength[i] = valueLabel(m_legsBox);
        m_legRate[i] = valueLabel(m_legsBox);
        lg->addWidget(m_legLength[i], i + 1, 2);
        lg->addWidget(m_legRate[i], i + 1, 3);
    }
    lg->setColumnStretch(1, 1);

    return m_legsBox;
}

QGroupBox *DroPanel::buildRunBox()
{
    m_runBox = new QGroupBox(this);
    auto *rg = new QGridLayout(m_runBox);
    m_line = valueLabel(m_runBox);
    m_elapsed = valueLabel(m_runBox);
    m_remaining = valueLabel(m_runBox);
    m_feed = valueLabel(m_runBox);
    m_lineCaption = new QLabel(m_runBox);
    m_elapsedCaption = new QLabel(m_runBox);
    m_remainingCaption = new QLabel(m_runBox);
    m_feedCaption = new QLabel(m_runBox);
    rg->addWidget(m_lineCaption, 0, 0);
    rg->addWidget(m_line, 0, 1);
    rg->addWidget(m_elapsedCaption, 1, 0);
    rg->addWidget(m_elapsed, 1, 1);
    rg->addWidget(m_remainingCaption, 2, 0);
    rg->addWidget(m_remaining, 2, 1);
    rg->addWidget(m_feedCaption, 3, 0);
    rg->addWidget(m_feed, 3, 1);
    return m_runBox;
}

void DroPanel::retranslate()
{
    m_axesBox->setTitle(m_work ? tr("Tool (work coordinates)") : tr("Tool (machine coordinates)"));
    m_workButton->setText(tr("Work", "read-out toggle: work (program) coordinates"));
    m_workButton->setToolTip(tr("Show the position in work coordinates: from program zero of "
                                "the active coordinate system (G54 ... G59.3, G92)"));
    m_machineButton->setText(tr("Machine", "read-out toggle: machine coordinates"));
    m_machineButton->setToolTip(tr("Show the position in machine coordinates"));
    m_system->setToolTip(tr("The coordinate system in effect (Machine ▸ Work Offsets…)"));
    m_toGoHeader->setText(tr("To go", "read-out column: distance to go of the current move"));
    m_toGoHeader->setToolTip(tr("Distance to go: what is left of the move executing, per axis"));
    m_commandedHeader->setText(tr("Commanded", "read-out column: commanded position"));
    m_actualHeader->setText(tr("Actual", "read-out column: actual (measured) position"));
    m_legsBox->setTitle(tr("Actuators"));
    m_strokeHeader->setText(tr("Stroke", "actuator travel range, shown as a bar"));
    m_lengthHeader->setText(tr("Length [mm]"));
    m_rateHeader->setText(tr("Rate [mm/s]", "actuator speed"));
    m_runBox->setTitle(tr("Program", "read-out group: the running program"));
    m_lineCaption->setText(tr("Line", "program line being executed"));
    m_elapsedCaption->setText(tr("Elapsed", "time since Cycle Start"));
    m_remainingCaption->setText(tr("Remaining", "time left in the program"));
    m_feedCaption->setText(tr("Feed override", "the feed in use, in percent of the programmed"));
    if (m_hasStatus)
        showState();
    else
        m_state->setText(tr("Idle", "machine state before the first status"));
}

void DroPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void DroPanel::setMachine(const MachineModel &m)
{
    for (int i = 0; i < 6; ++i)
        m_legBars[i]->setRange(m.actuators[i].strokeMinMm, m.actuators[i].strokeMaxMm);
}

void DroPanel::setInches(bool inches)
{
    m_inches = inches;
}

namespace {

QString axisValue(int axis, double value, bool inches)
{
    if (axis < 3)
        return inches ? formatFixed(value / kMmPerInch, 4) : formatFixed(value, 3);
    return formatFixed(value, 3);
}

} // namespace

QString DroPanel::axisText(int axis, bool actual) const
{
    return (actual ? m_actual : m_commanded)[std::size_t(axis)]->text();
}

QString DroPanel::legText(int leg) const
{
    return m_legLength[std::size_t(leg)]->text();
}

void DroPanel::setPose(const Pose &commanded, const LegVector &lengths)
{
    m_shownCommanded = commanded;
    m_shownActual = commanded;
    m_toGoValue.reset();
    showAxes();
    for (int i = 0; i < 6; ++i) {
        m_legBars[i]->setLength(lengths[i]);
        m_legLength[i]->setText(formatFixed(lengths[i], 3));
        m_legRate[i]->setText(formatFixed(0.0, 2));
    }
}

void DroPanel::setSample(const control::ControlSample &s)
{
    m_shownCommanded = s.poseDesired;
    m_shownActual = s.poseActual;
    showAxes();
    for (int i = 0; i < 6; ++i) {
        m_legBars[i]->setLength(s.lengthActual[i]);
        m_legLength[i]->setText(formatFixed(s.lengthActual[i], 3));
        m_legRate[i]->setText(formatFixed(s.rateActual[i], 2));
    }
    m_line->setText(QString::number(s.line));
    m_feed->setText(QStringLiteral("%1 %").arg(100.0 * s.feedScale, 0, 'f', 0));
}

void DroPanel::setWorkFrame(const WorkFrame &frame)
{
    m_frame = frame;
    showSystem();
    showAxes();
}

void DroPanel::setDistanceToGo(const std::optional<gcode::Position> &toGo)
{
    m_toGoValue = toGo;
    showAxes();
}

void DroPanel::setWorkCoordinates(bool work)
{
    if (work != m_workButton->isChecked())
        (work ? m_workButton : m_machineButton)->setChecked(true); // (comes back here)
    if (work == m_work)
        return;
    m_work = work;
    QSettings().setValue(QStringLiteral("dro/workCoordinates"), work);
    retranslate();
    showAxes();
}

void DroPanel::showAxes()
{
    const auto frame = [this](const Pose &p) {
        const gcode::Position machine = motion::toPosition(p);
        return m_work ? m_frame.toWork(machine) : machine;
    };
    const gcode::Position commanded = frame(m_shownCommanded);
    const gcode::Position actual = frame(m_shownActual);
    for (std::size_t i = 0; i < 6; ++i) {
        m_commanded[i]->setText(axisValue(int(i), commanded[i], m_inches));
        m_actual[i]->setText(axisValue(int(i), actual[i], m_inches));
        m_toGo[i]->setText(axisValue(int(i), m_toGoValue ? (*m_toGoValue)[i] : 0.0, m_inches));
    }
    // The system is named in work coordinates only: machine coordinates have none.
    m_system->setVisible(m_work);
}

QString DroPanel::toGoText(int axis) const
{
    return m_toGo[std::size_t(axis)]->text();
}

void DroPanel::setLinuxcncSystem(const QString &name)
{
    m_lcncSystem = name;
    showSystem();
}

void DroPanel::showSystem()
{
    m_system->setText(m_lcncSystem.isEmpty()
                          ? m_frame.name()
                          : tr("%1 · LinuxCNC %2", "HexaMill's system, LinuxCNC's active one")
                                .arg(m_frame.name(), m_lcncSystem));
}

QString DroPanel::systemText() const
{
    return m_system->text();
}

void DroPanel::setLine(std::uint32_t line, const QString &file, std::uint32_t fileLine)
{
    if (line == 0) {
        m_line->setText(QStringLiteral("–"));
        m_line->setToolTip(QString());
        return;
    }
    if (file.isEmpty()) {
        m_line->setText(QString::number(line));
        m_line->setToolTip(QString());
        return;
    }
    const QString name = QFileInfo(file).fileName();
    m_line->setText(QStringLiteral("%1 (%2:%3)").arg(line).arg(name).arg(fileLine));
    m_line->setToolTip(QStringLiteral("%1:%2").arg(QDir::toNativeSeparators(file)).arg(fileLine));
}

QString DroPanel::lineText() const
{
    return m_line->text();
}

void DroPanel::setStatus(const control::RunnerStatus &st)
{
    m_shownState = st.state;
    m_shownAborted = st.aborted;
    m_shownFrozen = st.frozen;
    m_hasStatus = true;
    showState();
    if (!st.loaded) { // (no program: no times, not the last program's)
        m_elapsed->setText(QStringLiteral("–"));
        m_remaining->setText(QStringLiteral("–"));
        return;
    }
    const double elapsed = st.state == control::MachineState::Idle ? 0.0 : st.metrics.cycleTimeS;
    m_elapsed->setText(formatDuration(elapsed));
    m_remaining->setText(formatDuration(std::max(0.0, st.duration - st.plannedTime)));
}

QString DroPanel::stateText() const
{
    return m_state->text();
}

void DroPanel::showState()
{
    // The words are the status bar's (runStateText); the colours are the banner's own.
    QColor colour;
    switch (m_shownState) {
    case control::MachineState::Idle:
        colour = QColor(0x60, 0x60, 0x60);
        break;
    case control::MachineState::Running:
        colour = QColor(0x2a, 0x8a, 0x3a);
        break;
    case control::MachineState::Stepping:
        colour = QColor(0x2a, 0x7a, 0xaa);
        break;
    case control::MachineState::Holding:
    case control::MachineState::Held:
        colour = QColor(0xd0, 0x8a, 0x10);
        break;
    case control::MachineState::Stopping:
        colour = QColor(0xb0, 0x50, 0x20);
        break;
    case control::MachineState::Alarm:
        colour = QColor(0xc0, 0x20, 0x20);
        break;
    case control::MachineState::Finished:
        colour = QColor(0x40, 0x40, 0x90);
        break;
    }
    m_state->setText(runStateText(m_shownState, m_shownAborted, m_shownFrozen));
    QPalette pal = m_state->palette();
    pal.setColor(QPalette::Window, colour);
    pal.setColor(QPalette::WindowText, Qt::white);
    m_state->setPalette(pal);
}

} // namespace hexamill::ui
