#pragma once

#include "hexamill/control/runner.h"
#include "hexamill/machine/machine_model.h"

#include <QWidget>

#include <array>

class QGroupBox;
class QLabel;

namespace hexamill::ui {

/// One leg's stroke as a bar: the stroke range, the length now, and how close it is to either
/// end (green, amber within 10 % of the stroke, red at the end).
class LegBar : public QWidget
{
    Q_OBJECT

public:
    explicit LegBar(QWidget *parent = nullptr);
    void setRange(double minMm, double maxMm);
    void setLength(double mm);
    double length() const { return m_length; }
    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    double m_min = 0.0, m_max = 1.0, m_length = 0.0;
};

/// Digital read-out: commanded and actual X Y Z A B C, the six legs (length with a stroke bar,
/// rate), the current line, elapsed and remaining time from the planned trajectory.
class DroPanel : public QWidget
{
    Q_OBJECT

public:
    explicit DroPanel(QWidget *parent = nullptr);

    void setMachine(const MachineModel &machine);
    void setSample(const control::ControlSample &sample);
    /// The line shown for the last sample, when it is not the sample's own: the program's line
    /// of a call, with the subroutine file and its line (`file` empty: just `line`; line 0:
    /// none, a new run).
    void setLine(std::uint32_t line, const QString &file = {}, std::uint32_t fileLine = 0);
    QString lineText() const; ///< for tests
    void setStatus(const control::RunnerStatus &status);
    void setPose(const Pose &commanded, const LegVector &lengths); ///< at rest
    void setInches(bool inches);

    QString axisText(int axis, bool actual) const; ///< for tests
    QString stateText() const;                     ///< for tests
    QString legText(int leg) const;                ///< for tests: its length

protected:
    void changeEvent(QEvent *event) override;

private:
    // The three groups: tool position, legs, the run.
    QGroupBox *buildAxesBox();
    QGroupBox *buildLegsBox();
    QGroupBox *buildRunBox();
    void retranslate();
    void showState();

    std::array<QLabel *, 6> m_commanded{}, m_actual{};
    std::array<QLabel *, 6> m_legLength{}, m_legRate{};
    std::array<LegBar *, 6> m_legBars{};
    QLabel *m_state, *m_line, *m_elapsed, *m_remaining, *m_feed;
    QGroupBox *m_axesBox, *m_legsBox, *m_runBox;
    QLabel *m_commandedHeader, *m_actualHeader, *m_strokeHeader, *m_lengthHeader, *m_rateHeader;
    QLabel *m_lineCaption, *m_elapsedCaption, *m_remainingCaption, *m_feedCaption;
    control::MachineState m_shownState = control::MachineState::Idle;
    bool m_hasStatus = false, m_shownAborted = false, m_shownFrozen = false;
    bool m_inches = false;
};

} // namespace hexamill::ui
