#include "ui/application.h"

#include "hexamill/version.h"
#include "ui/main_window.h"
#include "ui/settings/preferences_dialog.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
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

    // Qt's own strings (button boxes, file dialogs) in the same language as HexaMill's.
    QTranslator *qt = newTranslator();
    if (qt->load(QLocale(inUse), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    return inUse;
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
    parser.process(app);

    MainWindow window;
    window.show();
    window.startSession(parser.positionalArguments());
    return app.exec();
}

} // namespace hexamill::ui
