#include "ui/run_controls.h"

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QSlider>
#include <QToolBar>

namespace hexamill::ui {

using control::MachineState;

namespace {

QAction *makeAction(QWidget *parent, const QString &icon, const QKeySequence &key)
{
    auto *a = new QAction(QIcon(QStringLiteral(":/icons/%1.svg").arg(icon)), QString(), parent);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    parent->addAction(a);
    return a;
}

/// The tool tip of an action: what it does, and its key.
QString tipWithKey(const QString &tip, const QAction *a)
{
    return QStringLiteral("%1 (%2)").arg(tip, a->shortcut().toString(QKeySequence::NativeText));
}

void setTexts(QAction *a, const QString &text, const QString &tip)
{
    a->setText(text);
    a->setToolTip(tipWithKey(tip, a));
    a->setStatusTip(tip);
}

} // namespace

RunControls::RunControls(QWidget *parent)
    : QObject(parent)
    , m_parent(parent)
{
    m_start = makeAction(parent, QStringLiteral("cycle-start"), QKeySequence(Qt::Key_F5));
    m_hold = makeAction(parent, QStringLiteral("feed-hold"), QKeySequence(Qt::Key_F6));
    m_resume = makeAction(parent, QStringLiteral("resume"), QKeySequence(Qt::Key_F7));
    m_single = makeAction(parent, QStringLiteral("single-block"), QKeySequence(Qt::Key_F8));
    m_single->setCheckable(true);
    m_step = makeAction(parent, QStringLiteral("step"), QKeySequence(Qt::Key_F10));
    m_stop = makeAction(parent, QStringLiteral("stop"), QKeySequence(Qt::Key_Escape));
    m_reset = makeAction(parent, QStringLiteral("reset"), QKeySequence(Qt::Key_F12));
    retranslate();
}

QString RunControls::startTip()
{
    return tr("Start the program (or resume it)");
}

void RunControls::retranslate()
{
    setTexts(m_start, tr("Cycle &Start"), startTip());
    setTexts(m_hold, tr("Feed &Hold"), tr("Decelerate along the path and hold"));
    setTexts(m_resume, tr("&Resume", "continue after a feed hold"),
             tr("Resume after a feed hold or M0"));
    setTexts(m_single, tr("Single &Block"), tr("Hold at the end of every block"));
    setTexts(m_step, tr("S&tep", "run one block"), tr("Run one block, then hold"));
    setTexts(m_stop, tr("St&op"), tr("Decelerate and end the program"));
    setTexts(m_reset, tr("R&eset"),
             tr("Clear an alarm or end a held program; the machine stays where it is"));
    updateStartTip();
    applySimulationOnly();
    if (!m_override)
        return;
    m_feedLabel->setText(tr("Feed", "toolbar label of the feed override slider"));
    m_override->setToolTip(tr("Feed override, 0-200 % (actuator limits still apply)"));
    m_speedLabel->setText(tr("Speed", "toolbar label of the simulation speed selector"));
    m_speed->setToolTip(tr("Simulation speed against real time"));
    const int fastest = m_speed->findData(0.0);
    if (fastest >= 0)
        m_speed->setItemText(fastest, tr("As fast as possible", "simulation speed"));
    applySimulationOnly();
}

void RunControls::setSimulationOnly(const QString &reason)
{
    if (reason == m_simulationOnly)
        return;
    const bool was = !m_simulationOnly.isEmpty();
    m_simulationOnly = reason;
    if (was && reason.isEmpty()) {
        retranslate(); // the usual tool tips back
        if (m_speed)
            m_speed->setEnabled(true);
    }
    applySimulationOnly();
}

void RunControls::applySimulationOnly()
{
    if (m_simulationOnly.isEmpty())
        return;
    for (QAction *a : {m_single, m_step, m_reset}) {
        a->setEnabled(false);
        a->setToolTip(m_simulationOnly);
        a->setStatusTip(m_simulationOnly);
    }
    if (m_speed) {
        m_speed->setEnabled(false);
        m_speed->setToolTip(m_simulationOnly);
    }
}

void RunControls::updateStartTip()
{
    m_start->setToolTip(m_start->isEnabled() ? tipWithKey(startTip(), m_start)
                                             : tr("Cycle Start is disabled: %1").arg(m_reason));
}

QList<QAction *> RunControls::actions() const
{
    return {m_start, m_hold, m_resume, m_single, m_step, m_stop, m_reset};
}

void RunControls::addTo(QToolBar *toolbar)
{
    for (QAction *a : actions())
        toolbar->addAction(a);
    toolbar->addSeparator();

    auto *box = new QWidget(toolbar);
    auto *l = new QHBoxLayout(box);
    l->setContentsMargins(4, 0, 4, 0);
    m_feedLabel = new QLabel(box);
    l->addWidget(m_feedLabel);
    m_override = new QSlider(Qt::Horizontal, box);
    m_override->setRange(0, 200);
    m_override->setValue(100);
    m_override->setPageStep(10);
    m_override->setTickInterval(50);
    m_override->setTickPosition(QSlider::TicksBelow);
    m_override->setFixedWidth(140);
    m_overrideLabel = new QLabel(QStringLiteral("100 %"), box);
    m_overrideLabel->setMinimumWidth(
        m_overrideLabel->fontMetrics().horizontalAdvance(QStringLiteral("200 %")));
    l->addWidget(m_override);
    l->addWidget(m_overrideLabel);
    connect(m_override, &QSlider::valueChanged, this, [this](int v) {
        m_overrideLabel->setText(QStringLiteral("%1 %").arg(v));
        emit feedOverrideChanged(v / 100.0);
    });
    l->addSpacing(12);
    m_speedLabel = new QLabel(box);
    l->addWidget(m_speedLabel);
    m_speed = new QComboBox(box);
    const double speeds[] = {0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0, 0.0};
    for (double s : speeds)
        m_speed->addItem(s > 0 ? QStringLiteral("× %1").arg(s) : QString(), s);
    m_speed->setCurrentIndex(2);
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this] { emit speedChanged(m_speed->currentData().toDouble()); });
    l->addWidget(m_speed);
    retranslate();
    box->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
    toolbar->addWidget(box);
}

double RunControls::feedOverride() const
{
    return m_override ? m_override->value() / 100.0 : 1.0;
}

void RunControls::setFeedOverride(double factor)
{
    if (m_override)
        m_override->setValue(int(std::lround(factor * 100.0)));
}

double RunControls::speed() const
{
    return m_speed ? m_speed->currentData().toDouble() : 1.0;
}

void RunControls::setSpeed(double factor)
{
    if (!m_speed)
        return;
    const int i = m_speed->findData(factor);
    if (i >= 0)
        m_speed->setCurrentIndex(i);
}

void RunControls::update(const control::RunnerStatus &st, bool ready, const QString &reason)
{
    const MachineState s = st.loaded ? st.state : MachineState::Idle;
    const bool idle = s == MachineState::Idle;
    const bool moving = s == MachineState::Running || s == MachineState::Stepping;
    const bool held = s == MachineState::Held || s == MachineState::Holding;
    const bool alarm = s == MachineState::Alarm;
    const bool finished = s == MachineState::Finished;
    m_reason = ready ? QString() : reason;
    if (alarm)
        m_reason = tr("Alarm: %1 - press Reset").arg(QString::fromStdString(st.alarm.message));

    // Finished (M30, M2 or Stop): Cycle Start runs it again from the start, as in LinuxCNC.
    m_start->setEnabled(ready && (idle || finished || s == MachineState::Held));
    updateStartTip();
    m_hold->setEnabled(ready && moving);
    m_resume->setEnabled(ready && held);
    m_step->setEnabled(ready && (idle || s == MachineState::Held || moving));
    m_stop->setEnabled(moving || held || s == MachineState::Stopping);
    m_reset->setEnabled(st.loaded && (alarm || finished || s == MachineState::Held || idle));
    m_single->setEnabled(!alarm);
    applySimulationOnly();
}

} // namespace hexamill::ui
