#include "ui/settings/preferences_dialog.h"

#include "ui/application.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace hexamill::ui {

QString PreferencesDialog::language()
{
    return QSettings().value(QStringLiteral("ui/language")).toString();
}

bool PreferencesDialog::inches()
{
    return QSettings().value(QStringLiteral("ui/inches"), false).toBool();
}

int PreferencesDialog::chartRateHz()
{
    return std::clamp(QSettings().value(QStringLiteral("ui/chartRateHz"), 30).toInt(), 10, 60);
}

PreferencesDialog::PreferencesDialog(QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Preferences"));
    m_language = new QComboBox(this);
    // Language names stay in their own language, so everyone finds theirs.
    const QString system = QLocale::system().nativeLanguageName();
    m_language->addItem(system.isEmpty() ? tr("System", "language: follow the system's locale")
                                         : tr("System (%1)", "language: follow the system's "
                                                             "locale; %1 = its language")
                                               .arg(system),
                        QString());
    for (const UiLanguage &l : uiLanguages())
        m_language->addItem(l.nativeName, l.code);
    m_language->setCurrentIndex(std::max(0, m_language->findData(language())));
    m_units = new QComboBox(this);
    m_units->addItem(tr("Millimetres"), false);
    m_units->addItem(tr("Inches"), true);
    m_units->setCurrentIndex(inches() ? 1 : 0);
    m_rate = new QSpinBox(this);
    m_rate->setRange(10, 60);
    m_rate->setSuffix(QStringLiteral(" Hz"));
    m_rate->setValue(chartRateHz());
    auto *form = new QFormLayout;
    form->addRow(tr("Language"), m_language);
    auto *note = new QLabel(tr("The language changes as soon as you press OK. Diagnostic and "
                               "alarm messages stay in English."),
                            this);
    note->setWordWrap(true);
    form->addRow(QString(), note);
    form->addRow(tr("Read-out units"), m_units);
    form->addRow(tr("Chart and read-out updates"), m_rate);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *l = new QVBoxLayout(this);
    l->addLayout(form);
    l->addWidget(buttons);
}

void PreferencesDialog::accept()
{
    QSettings s;
    s.setValue(QStringLiteral("ui/language"), m_language->currentData());
    s.setValue(QStringLiteral("ui/inches"), m_units->currentData());
    s.setValue(QStringLiteral("ui/chartRateHz"), m_rate->value());
    QDialog::accept();
}

} // namespace hexamill::ui
