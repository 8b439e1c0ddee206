#pragma once

#include <QList>
#include <QString>
#include <QStringList>

/// Registers the ui library's resources (icons); idempotent. (The translations are embedded by
/// qt_add_translations and need no registration.)
void hexamillInitUiResources();

namespace hexamill::ui {

/// A language of the user interface.
struct UiLanguage
{
    QString code;       ///< "en", "de", "id"
    QString nativeName; ///< the language's own name ("Deutsch"), never translated
};

/// The languages HexaMill's user interface comes in, English (the source language) first.
QList<UiLanguage> uiLanguages();

/// Installs HexaMill's and Qt's translations (qtbase_*.qm from qtTranslationFolders(), for the
/// standard dialogs, when Qt's translations are installed or bundled; for Indonesian, which Qt
/// has no catalogue for, HexaMill's own :/i18n/hexamill_qt_id.qm) for `language` ("" = follow the
/// system locale), replacing any installed by an earlier call; open widgets get
/// QEvent::LanguageChange and retranslate. A locale HexaMill has no translation for gets English.
/// Returns the code of the language in use ("en", "de", "id").
QString installTranslations(const QString &language);

/// Where qtbase_<lang>.qm is looked for: Qt's translations folder (QLibraryInfo; the AppImage's
/// qt.conf points it into the bundle), then <executable>/../share/qt6/translations, the bundle's
/// layout, for a relocated bundle whose Qt does not know it.
QStringList qtTranslationFolders();

/// The files of the translators installTranslations() installed, in that order (Qt searches
/// the last one first).
QStringList installedTranslationFiles();

/// What `hexamill --show-translations` prints: one "translation: FILE" line per installed
/// translator, and "standard buttons: Save | Discard | Cancel" as a QMessageBox shows them.
QString translationReport();

/// Creates the QApplication, installs translations, opens the main window with the default
/// machine (and the program named on the command line, if any) and runs the event loop.
int runApplication(int &argc, char **argv);

} // namespace hexamill::ui
