#pragma once

#include <QPointer>
#include <QWidget>

#include <array>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace hexamill::ui {

/// Jog buttons for X Y Z A B C (continuous while held, or one increment per press: 0.01, 0.1,
/// 1, 10 mm and 0.1, 1, 5°), jog speeds, Home all and whether the machine is homed. The keys
/// are LinuxCNC AXIS's where it has them and act only when the keyboard is not in a text
/// field or a list (the program editor, the MDI line, ...), so they never clash with editing:
///   Left/Right X−/X+, Down/Up Y−/Y+, Page Down/Page Up Z−/Z+, [ ] A−/A+,
///   ; ' B−/B+, , . C−/C+, I the next linear increment (Shift+I angular), C continuous,
///   Ctrl+Home Home all.
class JogPanel : public QWidget
{
    Q_OBJECT

public:
    explicit JogPanel(QWidget *parent = nullptr);

    /// The increment for `axis` (0 ... 5) [mm or deg]; 0: continuous.
    double increment(int axis) const;
    /// Selects a linear increment [mm] or angular one [deg] from the lists (0: continuous).
    void setLinearIncrement(double mm);
    void setAngularIncrement(double deg);
    double linearSpeed() const;  ///< [mm/min]
    double angularSpeed() const; ///< [deg/min]
    void setAvailable(bool available, const QString &reason = {});
    void setHomed(bool homed);
    /// Home all on its own (after setAvailable): LinuxCNC homes while jogging is not possible.
    void setHomeAvailable(bool available, const QString &reason = {});
    /// Continuous jogging offered or not (LinuxCNC: only increments), and why not: the
    /// "Continuous" entries are disabled with `reason` as their tool tip, the C key does nothing,
    /// and a continuous choice becomes the smallest increment.
    void setContinuousAllowed(bool allowed, const QString &reason = {});
    bool continuousAllowed() const { return m_continuousAllowed; }
    QComboBox *linearIncrementBox() const { return m_linear; }
    QComboBox *angularIncrementBox() const { return m_angular; }
    QPushButton *button(int axis, int sign) const;
    QPushButton *homeButton() const { return m_home; }
    QString homedText() const; ///< for tests

    /// The keys work while `window` is the active window (application event filter).
    void attachKeys(QWidget *window);
    /// No jog keys while the keyboard focus is inside `widget` (the program editor, ...).
    void excludeFromKeys(QWidget *widget) { m_excluded.push_back(widget); }
    /// Axis and direction of a jog key (-1: not a jog key).
    static int axisForKey(int key, int *sign);

signals:
    void jogPressed(int axis, int sign);
    void jogReleased(int axis);
    void homeRequested();
    void speedChanged();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    bool keysActive() const;
    bool handleKey(QKeyEvent *event, bool press);
    void applyContinuous();

    std::array<QPushButton *, 12> m_buttons{}; ///< axis * 2 + (sign > 0)
    QComboBox *m_linear, *m_angular;
    QDoubleSpinBox *m_linearSpeed, *m_angularSpeed;
    QPushButton *m_home;
    QLabel *m_homed, *m_linearLabel, *m_angularLabel, *m_speedLabel, *m_keysHint;
    QWidget *m_window = nullptr;
    std::vector<QPointer<QWidget>> m_excluded;
    bool m_available = true, m_isHomed = false;
    bool m_continuousAllowed = true;
    QString m_continuousReason;
    int m_keyAxis = -1; ///< the axis a held key jogs
};

} // namespace hexamill::ui
