#pragma once

#include "hexamill/gcode/program.h"

#include <QDialog>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace hexamill::ui {

/// The Work Offsets page (Machine ▸ Work Offsets…), like AXIS's offset table: the origins of
/// G54 ... G59.3 in machine coordinates and the G92 offset, X Y Z [mm] and A B C [deg], each a
/// spin box (no other input is possible), and Touch Off as AXIS has it: "the current point is
/// X = 0 in G55" sets that system's origin (G10 L20: origin = machine - G92 - value) or, for
/// G92, the G92 offset from the active system (origin + G92 = machine - value). Not modal:
/// it stays open beside the read-out; Apply and Touch Off emit applied(), and the window
/// validates the program again. The one place the work offsets are edited.
class WorkOffsetsDialog : public QDialog
{
    Q_OBJECT

public:
    static constexpr int kRows = 10; ///< G54 ... G59.3, then G92
    static constexpr int kG92Row = 9;
    using Table = std::array<gcode::Position, 9>;

    explicit WorkOffsetsDialog(QWidget *parent = nullptr);

    /// Shows the offsets in use: `active` (0 ... 8) is the system MDI and the read-out are in,
    /// `g54Note` says where G54 comes from when it is not the machine's own (empty: it is).
    void setOffsets(const Table &table, const gcode::Position &g92, int active,
                    const QString &g54Note);
    Table table() const;
    gcode::Position g92() const;
    /// Where the machine stands (machine coordinates), for Touch Off.
    void setMachinePosition(const gcode::Position &position);
    /// X Y Z shown and typed in inches (the read-out's preference); table(), g92() and
    /// touchOff()'s machine side stay in mm. A value not edited keeps its exact mm.
    void setInches(bool inches);
    bool inches() const { return m_inches; }
    /// Touch Off: axis `axis` (0 ... 5) of the machine position is `value` [mm or in as shown,
    /// deg] in `row` (0 ... 8 a system, kG92Row the G92 offset); then applied().
    void touchOff(int row, int axis, double value);

    QDoubleSpinBox *field(int row, int axis) const
    {
        return m_fields[std::size_t(row)][std::size_t(axis)];
    }
    QComboBox *touchSystem() const { return m_touchSystem; }
    QComboBox *touchAxis() const { return m_touchAxis; }
    QDoubleSpinBox *touchValue() const { return m_touchValue; }
    QPushButton *touchButton() const { return m_touchButton; }
    QPushButton *applyButton() const { return m_apply; }
    static QString rowName(int row); ///< "G54" ... "G59.3", "G92"

signals:
    /// The operator applied the page (Apply or Touch Off): table() and g92() are to be used.
    void applied();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void setEdited(bool edited);
    void showValues(); ///< m_mm into the fields, in the shown unit
    void setUnits(QDoubleSpinBox *field, int axis) const;
    double toMm(int axis, double shown) const; ///< (A B C: degrees either way)

    std::array<std::array<QDoubleSpinBox *, 6>, kRows> m_fields{};
    std::array<QLabel *, kRows> m_rowLabels{};
    QLabel *m_intro, *m_note, *m_position, *m_touchCaption, *m_touchIs, *m_touchIn;
    QComboBox *m_touchSystem, *m_touchAxis;
    QDoubleSpinBox *m_touchValue;
    QPushButton *m_touchButton, *m_apply, *m_revert, *m_close;
    gcode::Position m_machine{};
    Table m_shownTable{};
    gcode::Position m_shownG92{};
    int m_active = 0;
    bool m_filling = false;
    bool m_inches = false;
    std::array<gcode::Position, kRows> m_mm{}; ///< the values, mm and deg, as set or edited
};

} // namespace hexamill::ui
