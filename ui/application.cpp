#include "ui/application.h"

#include "hexamill/version.h"
#include "ui/main_window.h"
#include "ui/settings/preferences_dialog.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QTextStream>
#include <QTranslator>

// Resources of a static library must be registered by hand (outside any namespace).
void hexamillInitUiResources()
{
    Q_INIT_RESOURCE(ui);
    Q_INIT_RESOURCE(help);
}

namespace hexamill::ui {

namespace {

/// Object name of the translators installTranslations() owns (children of the application).
constexpr char kTranslatorName[] = "hexamill-translator";

/// Where qt_add_translations puts the .qm files (RESOURCE_PREFIX in translations.cmake).
QString embeddedTranslations()
{
    return QStringLiteral(":/i18n");
}

QTranslator *newTranslator()
{
    auto *t = new QTranslator(QCoreApplication::instance());
    t->setObjectName(QLatin1String(kTranslatorName));
    return t;
}

/// Loads `<name>_<language>.qm` from the first folder that has it and installs it (it is then
/// searched before the translators installed earlier); false if no folder has one.
bool installCatalogue(const QString &name, const QString &language, const QStringList &folders)
{
    for (const QString &folder : folders) {
        QTranslator *t = newTranslator();
        if (t->load(QLocale(language), name, QStringLiteral("_"), folder)) {
            QCoreApplication::installTranslator(t);
            return true;
        }
        delete t;
    }
    return false;
}

} // namespace

QList<UiLanguage> uiLanguages()
{
    return {{QStringLiteral("en"), QStringLiteral("English")},
            {QStringLiteral("de"), QStringLiteral("Deutsch")},
            {QStringLiteral("id"), QStringLiteral("Bahasa Indonesia")}};
}

QString installTranslations(const QString &language)
{
    QCoreApplication *app = QCoreApplication::instance();
    const QList<QTranslator *> old = app->findChildren<QTranslator *>(
        QLatin1String(kTranslatorName), Qt::FindDirectChildrenOnly);
    for (QTranslator *t : old) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }

    // QTranslator::load(QLocale, ...) tries each of the locale's UI languages in turn
    // (de_AT, de, ...); English has a file too, for its plural forms ("1 error", "2 errors").
    const QLocale wanted = language.isEmpty() ? QLocale::system() : QLocale(language);
    QTranslator *own = newTranslator();
    QString inUse = QStringLiteral("en");
    if (own->load(wanted, QStringLiteral("hexamill"), QStringLiteral("_"), embeddedTranslations())
        || own->load(QStringLiteral("hexamill_en"), embeddedTranslations())) {
        inUse = QLocale(own->language()).name().section(QLatin1Char('_'), 0, 0);
        QCoreApplication::installTranslator(own);
    } else {
        delete own;
    }

    // Qt's own strings (button boxes, file dialogs) in the same language as HexaMill's, then
    // HexaMill's own catalogue of Qt's strings for the languages Qt has none for (Indonesian),
    // installed last so that it is searched first.
    installCatalogue(QStringLiteral("qtbase"), inUse, qtTranslationFolders());
    installCatalogue(QStringLiteral("hexamill_qt"), inUse, {embeddedTranslations()});
    return inUse;
}

QStringList qtTranslationFolders()
{
    QStringList folders{QLibraryInfo::path(QLibraryInfo::TranslationsPath)};
    const QString bundled = QDir::cleanPath(QCoreApplication::applicationDirPath()
                                            + QStringLiteral("/../share/qt6/translations"));
    if (!folders.contains(bundled))
        folders.append(bundled);
    return folders;
}

QStringList installedTranslationFiles()
{
    QStringList files;
    const QList<QTranslator *> all = QCoreApplication::instance()->findChildren<QTranslator *>(
        QLatin1String(kTranslatorName), Qt::FindDirectChildrenOnly);
    for (const QTranslator *t : all)
        files.append(t->filePath());
    return files;
}

QString translationReport()
{
    QString report;
    QTextStream out(&report);
    for (const QString &file : installedTranslationFiles())
        out << "translation: " << file << '\n';
    // The buttons of a standard dialog, as the user would see them.
    QMessageBox box(QMessageBox::Question, QString(), QString(),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    QStringList buttons;
    for (const QMessageBox::StandardButton b :
         {QMessageBox::Save, QMessageBox::Discard, QMessageBox::Cancel})
        buttons.append(box.button(b)->text());
    out << "standard buttons: " << buttons.join(QLatin1String(" | ")) << '\n';
    return report;
}

int runApplication(int &argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("HexaMill"));
    QApplication::setOrganizationName(QStringLiteral("HexaMill"));
    QApplication::setApplicationVersion(QString::fromLatin1(kVersion));
    QApplication::setDesktopFileName(QStringLiteral("hexamill"));
    installTranslations(PreferencesDialog::language());

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "CNC HMI and simulator for a five-axis hexapod mill"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QApplication::translate("main", "G-code program to open"));
    const QCommandLineOption showTranslations(
        QStringLiteral("show-translations"),
        QApplication::translate("main", "Print the translation files in use and the buttons of "
                                        "a standard dialog, then exit"));
    parser.addOption(showTranslations);
    parser.process(app);
    if (parser.isSet(showTranslations)) {
        QTextStream(stdout) << translationReport();
        return 0;
    }

    MainWindow window;
    window.show();
    window.startSession(parser.positionalArguments());
    return app.exec();
}

} // namespace hexamill::ui
