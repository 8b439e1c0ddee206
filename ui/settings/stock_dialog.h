#pragma once

#include "hexamill/validate/stock.h"

#include <QDialog>

#include <array>
#include <optional>

class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QRadioButton;

namespace hexamill::ui {

/// Program ▸ Stock…: where the stock comes from for the open program. Either from the program
/// (its STOCK comment, else its cutting moves' extents, as validation found it) or the
/// operator's numbers: the corner with the smallest X Y Z and the sizes along X Y Z, in the
/// program's work coordinates [mm]. The window stores the choice with the program.
class StockDialog : public QDialog
{
    Q_OBJECT

public:
    /// `operatorStock`: the numbers stored with the program (none: from the program);
    /// `shown`: the stock the 3D view shows now and `shownFrom` where it came from (they fill
    /// the fields when there are no stored numbers); `fixtureMm`: its fixture height.
    StockDialog(const std::optional<validate::StockBox> &operatorStock,
                const std::optional<validate::StockBox> &shown, validate::StockSource shownFrom,
                double fixtureMm, QWidget *parent = nullptr);

    /// The operator's stock (nullopt: from the program).
    std::optional<validate::StockBox> stock() const;
    /// Sets the operator's numbers (and selects them).
    void setStock(const validate::StockBox &stock);

    QRadioButton *fromProgramButton() const { return m_fromProgram; }
    QRadioButton *operatorButton() const { return m_operator; }
    /// 0 ... 2: X Y Z of the corner, 3 ... 5: the sizes along X Y Z.
    QDoubleSpinBox *field(int i) const { return m_fields[std::size_t(i)]; }

    /// Where a stock came from, in words.
    static QString sourceText(validate::StockSource source);

private:
    void updateEnabled();

    QRadioButton *m_fromProgram = nullptr, *m_operator = nullptr;
    std::array<QDoubleSpinBox *, 6> m_fields{};
    QLabel *m_note = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
};

} // namespace hexamill::ui
