#pragma once

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace hexamill::ui {

/// Preferences kept in QSettings: language (applied at once by the main window), length units
/// of the read-outs, chart update rate.
class PreferencesDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(QWidget *parent = nullptr);

    /// "" = follow the system, else "en", "de", "id".
    static QString language();
    static bool inches();
    static int chartRateHz();

    /// The language selector (for tests).
    QComboBox *languageBox() const { return m_language; }

public slots:
    void accept() override;

private:
    QComboBox *m_language, *m_units;
    QSpinBox *m_rate;
};

} // namespace hexamill::ui
