#include "ui/settings/work_offset_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace hexamill::ui {

WorkOffsetDialog::WorkOffsetDialog(const gcode::Position &offset, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Work offset (G54)"));
    auto *form = new QFormLayout;
    const char *names[6] = {"X", "Y", "Z", "A", "B", "C"};
    for (int i = 0; i < 6; ++i) {
        auto *s = new QDoubleSpinBox(this);
        s->setRange(i < 3 ? -10000 : -360, i < 3 ? 10000 : 360);
        s->setDecimals(3);
        s->setSuffix(i < 3 ? QStringLiteral(" mm") : QStringLiteral(" °"));
        s->setValue(offset[std::size_t(i)]);
        s->setObjectName(QString::fromLatin1(names[i]));
        form->addRow(QString::fromLatin1(names[i]), s);
        m_fields[std::size_t(i)] = s;
    }
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *l = new QVBoxLayout(this);
    l->addWidget(new QLabel(tr("Where the program's zero is on this machine (machine coordinates). "
                               "A G10 L2 P1 in the program replaces it."),
                            this));
    l->addLayout(form);
    l->addWidget(buttons);
}

gcode::Position WorkOffsetDialog::offset() const
{
    gcode::Position p{};
    for (int i = 0; i < 6; ++i)
        p[std::size_t(i)] = m_fields[std::size_t(i)]->value();
    return p;
}

} // namespace hexamill::ui
