#pragma once

#include "hexamill/gcode/program.h"

#include <QDialog>

#include <array>

class QDoubleSpinBox;

namespace hexamill::ui {

/// The work offset (G54 origin in machine coordinates) given from outside the program: real
/// programs put their zero on the stock, not on the machine.
class WorkOffsetDialog : public QDialog
{
    Q_OBJECT

public:
    WorkOffsetDialog(const gcode::Position &offset, QWidget *parent = nullptr);
    gcode::Position offset() const;

private:
    std::array<QDoubleSpinBox *, 6> m_fields{};
};

} // namespace hexamill::ui
