#pragma once

#include <QDialog>
#include <QStringList>

#include <string>
#include <vector>

class QComboBox;
class QListWidget;
class QSpinBox;

namespace hexamill::ui {

/// Preferences kept in QSettings: language (applied at once by the main window), length units
/// of the read-outs, chart update rate, and the folders searched for the files of
/// `o<name> call` (after the program's own folder, which the parser searches first).
class PreferencesDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(QWidget *parent = nullptr);

    /// "" = follow the system, else "en", "de", "id".
    static QString language();
    static bool inches();
    static int chartRateHz();
    /// The subroutine folders, in search order.
    static QStringList subroutineFolders();
    /// The same as the parser takes them (gcode::ParseOptions::subroutinePath): file-system
    /// encoded.
    static std::vector<std::string> subroutinePath();

    /// Appends a folder to the subroutine list (what Add… does with the folder chosen);
    /// false when it is already listed or empty.
    bool addSubroutineFolder(const QString &folder);
    /// The folders as the list shows them now (not yet stored), for tests.
    QStringList listedSubroutineFolders() const;
    QListWidget *subroutineList() const { return m_folders; }

    /// The language selector (for tests).
    QComboBox *languageBox() const { return m_language; }

public slots:
    void accept() override;

private:
    QWidget *createSubroutineBox();
    /// Marks the folders that do not exist (they are kept: a network drive may be away).
    void markMissingFolders();

    QComboBox *m_language, *m_units;
    QSpinBox *m_rate;
    QListWidget *m_folders = nullptr;
};

} // namespace hexamill::ui
