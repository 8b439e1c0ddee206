#include "ui/settings/work_offsets_dialog.h"

#include "ui/format.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <utility>

namespace hexamill::ui {

namespace {

const char *const kOffsetAxes[6] = {"X", "Y", "Z", "A", "B", "C"}; // axis words: not translated

constexpr double kMmPerInch = 25.4;

/// A validated number (its unit set by setUnits): the spin box takes nothing else.
QDoubleSpinBox *offsetField(QWidget *parent)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setAlignment(Qt::AlignRight);
    s->setAccelerated(true);
    return s;
}

} // namespace

void WorkOffsetsDialog::setUnits(QDoubleSpinBox *f, int axis) const
{
    const bool linear = axis < 3;
    const bool inch = linear && m_inches;
    f->setRange(linear ? (inch ? -10000.0 / kMmPerInch : -10000.0) : -360.0,
                linear ? (inch ? 10000.0 / kMmPerInch : 10000.0) : 360.0);
    f->setDecimals(inch ? 4 : 3); // as the read-out shows them
    f->setSingleStep(linear ? (inch ? 0.01 : 0.1) : 1.0);
    f->setSuffix(linear ? (inch ? QStringLiteral(" in") : QStringLiteral(" mm"))
                        : QStringLiteral(" °"));
}

double WorkOffsetsDialog::toMm(int axis, double shown) const
{
    return axis < 3 && m_inches ? shown * kMmPerInch : shown;
}

void WorkOffsetsDialog::setInches(bool inches)
{
    if (inches == m_inches)
        return;
    m_inches = inches;
    showValues();
    setMachinePosition(m_machine);
}

void WorkOffsetsDialog::showValues()
{
    const bool filling = std::exchange(m_filling, true);
    for (int r = 0; r < kRows; ++r)
        for (int a = 0; a < 6; ++a) {
            QDoubleSpinBox *f = field(r, a);
            setUnits(f, a);
            const double mm = m_mm[std::size_t(r)][std::size_t(a)];
            f->setValue(a < 3 && m_inches ? mm / kMmPerInch : mm);
        }
    setUnits(m_touchValue, m_touchAxis->currentIndex());
    m_filling = filling;
}

QString WorkOffsetsDialog::rowName(int row)
{
    return row == kG92Row ? QStringLiteral("G92") : coordSystemName(row);
}

WorkOffsetsDialog::WorkOffsetsDialog(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("WorkOffsetsPage"));
    auto *layout = new QVBoxLayout(this);
    m_intro = new QLabel(this);
    m_intro->setWordWrap(true);
    layout->addWidget(m_intro);

    auto *grid = new QGridLayout;
    for (int a = 0; a < 6; ++a)
        grid->addWidget(
            new QLabel(QStringLiteral("<b>%1</b>").arg(QLatin1String(kOffsetAxes[a])), this), 0,
            a + 1, Qt::AlignCenter);
    for (int r = 0; r < kRows; ++r) {
        m_rowLabels[std::size_t(r)] = new QLabel(rowName(r), this);
        grid->addWidget(m_rowLabels[std::size_t(r)], r + 1, 0);
        for (int a = 0; a < 6; ++a) {
            QDoubleSpinBox *f = offsetField(this);
            setUnits(f, a);
            f->setObjectName(QStringLiteral("%1%2").arg(rowName(r), QLatin1String(kOffsetAxes[a])));
            connect(f, &QDoubleSpinBox::valueChanged, this, [this, r, a](double shown) {
                if (m_filling)
                    return;
                m_mm[std::size_t(r)][std::size_t(a)] = toMm(a, shown);
                setEdited(true);
            });
            m_fields[std::size_t(r)][std::size_t(a)] = f;
            grid->addWidget(f, r + 1, a + 1);
        }
    }
    layout->addLayout(grid);
    m_note = new QLabel(this);
    m_note->setWordWrap(true);
    layout->addWidget(m_note);

    // Touch Off: "the current point is X = 0 in G55".
    m_position = new QLabel(this);
    layout->addWidget(m_position);
    auto *touch = new QHBoxLayout;
    m_touchCaption = new QLabel(this);
    m_touchAxis = new QComboBox(this);
    for (const char *a : kOffsetAxes)
        m_touchAxis->addItem(QLatin1String(a));
    m_touchIs = new QLabel(this);
    m_touchValue = offsetField(this);
    setUnits(m_touchValue, 0);
    m_touchIn = new QLabel(this);
    m_touchSystem = new QComboBox(this);
    for (int r = 0; r < kRows; ++r)
        m_touchSystem->addItem(rowName(r));
    m_touchButton = new QPushButton(this);
    m_touchButton->setObjectName(QStringLiteral("TouchOff"));
    connect(m_touchAxis, &QComboBox::currentIndexChanged, this,
            [this](int axis) { setUnits(m_touchValue, axis); });
    connect(m_touchButton, &QPushButton::clicked, this, [this] {
        touchOff(m_touchSystem->currentIndex(), m_touchAxis->currentIndex(), m_touchValue->value());
    });
    for (QWidget *w :
         std::initializer_list<QWidget *>{m_touchCaption, m_touchAxis, m_touchIs, m_touchValue,
                                          m_touchIn, m_touchSystem, m_touchButton})
        touch->addWidget(w);
    touch->addStretch(1);
    layout->addLayout(touch);

    auto *buttons = new QDialogButtonBox(this);
    m_apply = buttons->addButton(QDialogButtonBox::Apply);
    m_revert = buttons->addButton(QDialogButtonBox::Reset);
    m_close = buttons->addButton(QDialogButtonBox::Close);
    // Enter in a field applies (a value typed and confirmed), never closes the page.
    for (QPushButton *b : {m_apply, m_revert, m_close, m_touchButton})
        b->setAutoDefault(false);
    m_apply->setDefault(true);
    connect(m_apply, &QPushButton::clicked, this, [this] {
        setEdited(false);
        emit applied();
    });
    connect(m_revert, &QPushButton::clicked, this,
            [this] { setOffsets(m_shownTable, m_shownG92, m_active, m_note->text()); });
    connect(m_close, &QPushButton::clicked, this, &QDialog::close);
    layout->addWidget(buttons);
    setEdited(false);
    retranslate();
}

void WorkOffsetsDialog::retranslate()
{
    setWindowTitle(tr("Work Offsets"));
    m_intro->setText(tr("Where program zero is for each coordinate system, in machine "
                        "coordinates; G92 is added to the system in use. A program that runs "
                        "in G55 is validated and run with the G55 row."));
    m_touchCaption->setText(tr("Touch off: the current point is", "followed by: X = 0 in G55"));
    m_touchIs->setText(QStringLiteral("="));
    m_touchIn->setText(tr("in", "touch off: ... X = 0 in G55"));
    m_touchButton->setText(tr("Touch Off"));
    m_touchButton->setToolTip(
        tr("Sets the offset so that the machine's current position reads this value"));
    m_apply->setToolTip(tr("Use these offsets: the program is validated again with them"));
    m_revert->setText(tr("Revert", "work offsets: back to the offsets in use"));
    m_revert->setToolTip(tr("Back to the offsets in use"));
    setMachinePosition(m_machine);
}

void WorkOffsetsDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

void WorkOffsetsDialog::setEdited(bool edited)
{
    m_apply->setEnabled(edited);
    m_revert->setEnabled(edited);
}

void WorkOffsetsDialog::setOffsets(const Table &table, const gcode::Position &g92, int active,
                                   const QString &g54Note)
{
    m_filling = true;
    m_shownTable = table;
    m_shownG92 = g92;
    m_active = active;
    for (int r = 0; r < kRows; ++r)
        m_mm[std::size_t(r)] = r == kG92Row ? g92 : table[std::size_t(r)];
    showValues();
    for (int r = 0; r < kRows; ++r) {
        // The system in use in bold, as AXIS marks it.
        m_rowLabels[std::size_t(r)]->setText(
            r == active ? QStringLiteral("<b>%1 ◀</b>").arg(rowName(r)) : rowName(r));
    }
    m_note->setText(g54Note);
    m_note->setVisible(!g54Note.isEmpty());
    if (m_touchSystem->currentIndex() < 0 || !isVisible())
        m_touchSystem->setCurrentIndex(active);
    m_filling = false;
    setEdited(false);
}

WorkOffsetsDialog::Table WorkOffsetsDialog::table() const
{
    Table t{};
    for (std::size_t r = 0; r < t.size(); ++r)
        t[r] = m_mm[r];
    return t;
}

gcode::Position WorkOffsetsDialog::g92() const
{
    return m_mm[std::size_t(kG92Row)];
}

void WorkOffsetsDialog::setMachinePosition(const gcode::Position &position)
{
    m_machine = position;
    QStringList parts;
    for (int a = 0; a < 6; ++a) {
        const double v = position[std::size_t(a)];
        parts << QStringLiteral("%1 %2").arg(QLatin1String(kOffsetAxes[a]),
                                             a < 3 && m_inches ? formatFixed(v / kMmPerInch, 4)
                                                               : formatFixed(v, 3));
    }
    m_position->setText(tr("Machine position: %1").arg(parts.join(QStringLiteral("  "))));
}

void WorkOffsetsDialog::touchOff(int row, int axis, double value)
{
    if (row < 0 || row >= kRows || axis < 0 || axis > 5)
        return;
    const auto a = std::size_t(axis);
    const double machine = m_machine[a];
    const double wanted = toMm(axis, value);
    // As LinuxCNC's touch-off (G10 L20): the work coordinate of the machine position becomes
    // `value` with the other offset of the sum kept.
    const std::size_t other = std::size_t(row == kG92Row ? m_active : kG92Row);
    m_mm[std::size_t(row)][a] = machine - m_mm[other][a] - wanted;
    showValues();
    setEdited(false);
    emit applied();
}

} // namespace hexamill::ui
