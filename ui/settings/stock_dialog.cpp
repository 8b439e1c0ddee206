#include "ui/settings/stock_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace hexamill::ui {

namespace {

/// The largest coordinate or size the dialog takes [mm] (a machine is a few metres).
constexpr double kStockFieldLimitMm = 10000.0;
/// The smallest size [mm]: a stock has a volume.
constexpr double kStockMinSizeMm = 0.01;

} // namespace

StockDialog::StockDialog(const std::optional<validate::StockBox> &operatorStock,
                         const std::optional<validate::StockBox> &shown,
                         validate::StockSource shownFrom, double fixtureMm, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Stock"));
    auto *layout = new QVBoxLayout(this);
    m_fromProgram = new QRadioButton(
        tr("From the program: its (STOCK …) comment, else the extents of its cutting moves"), this);
    m_operator = new QRadioButton(tr("These dimensions (work coordinates):"), this);
    layout->addWidget(m_fromProgram);
    layout->addWidget(m_operator);

    auto *grid = new QGridLayout;
    const QString corner[3] = {tr("X min"), tr("Y min"), tr("Z min")};
    const QString size[3] = {tr("Width (X)"), tr("Length (Y)"), tr("Height (Z)")};
    for (int i = 0; i < 6; ++i) {
        auto *f = new QDoubleSpinBox(this);
        f->setDecimals(3);
        f->setSuffix(tr(" mm"));
        f->setRange(i < 3 ? -kStockFieldLimitMm : kStockMinSizeMm, kStockFieldLimitMm);
        f->setObjectName(QStringLiteral("stockField%1").arg(i));
        m_fields[std::size_t(i)] = f;
        auto *label = new QLabel(i < 3 ? corner[i] : size[i - 3], this);
        label->setBuddy(f);
        grid->addWidget(label, i % 3, i < 3 ? 0 : 2);
        grid->addWidget(f, i % 3, i < 3 ? 1 : 3);
    }
    layout->addLayout(grid);

    m_note = new QLabel(this);
    m_note->setWordWrap(true);
    QString note = shown ? tr("Shown now: %1, %2 × %3 × %4 mm.")
                               .arg(sourceText(shownFrom))
                               .arg(shown->size().x(), 0, 'f', 1)
                               .arg(shown->size().y(), 0, 'f', 1)
                               .arg(shown->size().z(), 0, 'f', 1)
                         : tr("The program gives no stock (no cutting moves).");
    if (shown && fixtureMm > 0.0)
        note += QLatin1Char(' ')
                + tr("It sits %1 mm above the table: clamp it on a fixture that high.")
                      .arg(fixtureMm, 0, 'f', 1);
    m_note->setText(note + QLatin1Char('\n')
                    + tr("Z min is usually minus the height: CAM programs have Z0 on the top of "
                         "the stock."));
    layout->addWidget(m_note);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(m_buttons);

    connect(m_operator, &QRadioButton::toggled, this, &StockDialog::updateEnabled);
    const std::optional<validate::StockBox> fill = operatorStock ? operatorStock : shown;
    setStock(fill.value_or(validate::StockBox{{0, 0, -20}, {100, 100, 0}}));
    m_fromProgram->setChecked(!operatorStock);
    m_operator->setChecked(operatorStock.has_value());
    updateEnabled();
}

void StockDialog::setStock(const validate::StockBox &stock)
{
    for (int i = 0; i < 3; ++i) {
        m_fields[std::size_t(i)]->setValue(stock.min[i]);
        m_fields[std::size_t(i + 3)]->setValue(stock.max[i] - stock.min[i]);
    }
    m_operator->setChecked(true);
}

std::optional<validate::StockBox> StockDialog::stock() const
{
    if (!m_operator->isChecked())
        return std::nullopt;
    validate::StockBox box;
    for (int i = 0; i < 3; ++i) {
        box.min[i] = m_fields[std::size_t(i)]->value();
        box.max[i] = box.min[i] + m_fields[std::size_t(i + 3)]->value();
    }
    return box;
}

QString StockDialog::sourceText(validate::StockSource source)
{
    switch (source) {
    case validate::StockSource::Comment:
        return tr("the program's STOCK comment");
    case validate::StockSource::Extents:
        return tr("the extents of the cutting moves");
    case validate::StockSource::Operator:
        return tr("the operator's numbers");
    case validate::StockSource::None:
        break;
    }
    return tr("none");
}

void StockDialog::updateEnabled()
{
    for (QDoubleSpinBox *f : m_fields)
        f->setEnabled(m_operator->isChecked());
}

} // namespace hexamill::ui
