#pragma once

#include "hexamill/gcode/program.h"

#include <QWidget>

#include <cstdint>

class QLabel;
class QProgressBar;

namespace hexamill::ui {

/// The active G-codes (motion, plane, units, distance mode, feed mode, coordinate system,
/// tool-length offset, path mode, arc distance mode) from the interpreter's modal state at the
/// executing command, and the live values beside them: programmed and actual feed, spindle S
/// and on/off, the tool in the spindle, progress and "line N of M".
class ModalStateBar : public QWidget
{
    Q_OBJECT

public:
    explicit ModalStateBar(QWidget *parent = nullptr);

    /// The state at the executing command; `programmedFeed` [mm/min] of the move (rapid: the
    /// move is a rapid; < 0: no move).
    void setModal(const gcode::ModalState &modal, double programmedFeedMmPerMin, bool rapid);
    /// The tool tip's speed [mm/min] (< 0: not known, at rest).
    void setActualFeed(double mmPerMin);
    /// Where the run is: `line` of `lines` and the fraction of the planned time done (< 0: no
    /// run; `what` names a manual move instead of a line when not empty).
    void setProgress(std::uint32_t line, std::uint32_t lines, double fraction,
                     const QString &what = {});

    /// "G1 G17 G21 G90 G94 G54 G49 G64 G91.1" (LinuxCNC's order of the groups).
    static QString codesText(const gcode::ModalState &modal);
    QString codes() const;  ///< for tests
    QString values() const; ///< for tests

protected:
    void changeEvent(QEvent *event) override;

private:
    void showValues();

    QLabel *m_codes, *m_values;
    QProgressBar *m_progress;
    gcode::ModalState m_modal;
    double m_programmed = -1.0, m_actual = -1.0;
    bool m_rapid = false;
    std::uint32_t m_line = 0, m_lines = 0;
    double m_fraction = -1.0;
    QString m_what;
};

} // namespace hexamill::ui
