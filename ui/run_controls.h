#pragma once

#include "hexamill/control/runner.h"

#include <QObject>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QToolBar;
class QWidget;

namespace hexamill::ui {

/// The machine's run controls, as a CNC has them: Cycle Start, Feed Hold, Resume, Single
/// Block, Step, Stop, Reset, feed override 0-200 % and the simulation speed. A state machine
/// on the runner's state (idle, running, stepping, holding, held, stopping, alarm, finished)
/// and on whether the program may run decides what is enabled; a program that fails validation
/// cannot be started, and says why.
class RunControls : public QObject
{
    Q_OBJECT

public:
    explicit RunControls(QWidget *parent);

    QAction *cycleStart() const { return m_start; }
    QAction *feedHold() const { return m_hold; }
    QAction *resume() const { return m_resume; }
    QAction *singleBlock() const { return m_single; }
    QAction *step() const { return m_step; }
    QAction *stop() const { return m_stop; }
    QAction *reset() const { return m_reset; }
    QList<QAction *> actions() const;

    /// Adds the buttons, the override slider and the speed selector to a toolbar.
    void addTo(QToolBar *toolbar);

    /// `ready`: a valid, analysed program is loaded into the simulation; else `reason` says why
    /// Cycle Start is disabled.
    void update(const control::RunnerStatus &status, bool ready, const QString &reason);

    double feedOverride() const;
    void setFeedOverride(double factor);
    /// Simulated seconds per wall second, 0 = as fast as possible.
    double speed() const;
    void setSpeed(double factor);
    QString disabledReason() const { return m_reason; }
    /// While connected to LinuxCNC, Single Block, Step, Reset and the simulation speed belong
    /// to the simulation: disabled, with `reason` as their tool tip (empty: as before).
    void setSimulationOnly(const QString &reason);
    QComboBox *speedBox() const { return m_speed; }

    /// Sets the texts in the current language (the main window calls it on a language
    /// change; the reason given to update() is the caller's to retranslate).
    void retranslate();

signals:
    void feedOverrideChanged(double factor);
    void speedChanged(double factor);

private:
    static QString startTip();
    void updateStartTip();
    void applySimulationOnly();

    QAction *m_start, *m_hold, *m_resume, *m_single, *m_step, *m_stop, *m_reset;
    QSlider *m_override = nullptr;
    QLabel *m_overrideLabel = nullptr;
    QLabel *m_feedLabel = nullptr, *m_speedLabel = nullptr;
    QComboBox *m_speed = nullptr;
    QString m_reason;
    QString m_simulationOnly;
    QWidget *m_parent;
};

} // namespace hexamill::ui
