// The translations, offscreen: every embedded .qm loads and translates key strings (menus, run
// controls, the validation status, the diagnostics table header, plural forms); a main window
// built with the German translator installed shows German menus; switching the language while
// it is open retranslates it (QEvent::LanguageChange) and switching back gives the English texts
// again; a locale without a translation gets English; the menus' keyboard accelerators are unique
// in every language; Preferences offers the languages.

#include "ui/application.h"
#include "ui/charts/charts_panel.h"
#include "ui/diagnostics/diagnostics_model.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/main_window.h"
#include "ui/run_controls.h"
#include "ui/settings/preferences_dialog.h"

#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QGroupBox>
#include <QHash>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSet>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QTranslator>
#include <QXmlStreamReader>

using namespace hexamill::ui;

namespace {

/// A string of the user interface, as lupdate keys it.
struct Key
{
    const char *context;
    const char *source;
    const char *comment = nullptr;
    /// A language whose word is the English one ("Program" is Indonesian too).
    const char *sameIn = nullptr;
};

/// Strings an operator sees first; each must be translated in every language.
const Key kKeyStrings[] = {
    {"hexamill::ui::MainWindow", "&File"},
    {"hexamill::ui::MainWindow", "&Edit"},
    {"hexamill::ui::MainWindow", "&Program", "menu", "id"},
    {"hexamill::ui::MainWindow", "&Machine"},
    {"hexamill::ui::MainWindow", "&View"},
    {"hexamill::ui::MainWindow", "&Help"},
    {"hexamill::ui::MainWindow", "&Validate"},
    {"hexamill::ui::MainWindow", "<span style='color:#2a8a3a'>valid</span> · cycle %1"},
    {"hexamill::ui::MainWindow", "Validation", "dock title: the diagnostics of the program"},
    {"hexamill::ui::RunControls", "Cycle &Start"},
    {"hexamill::ui::RunControls", "Feed &Hold"},
    {"hexamill::ui::RunControls", "Single &Block"},
    {"hexamill::ui::RunControls", "Cycle Start is disabled: %1"},
    {"hexamill::ui::MachineState", "RUNNING"},
    {"hexamill::ui::DiagnosticsModel", "Severity"},
    {"hexamill::ui::DiagnosticsModel", "Message"},
    {"hexamill::ui::DiagnosticsPanel", "No program loaded."},
    {"hexamill::ui::DiagnosticsPanel", "<b style='color:#2a8a3a'>Valid</b> on this machine"},
    {"hexamill::ui::DroPanel", "Actuators"},
    {"hexamill::ui::ChartsPanel", "Lengths"},
    {"hexamill::ui::PreferencesDialog", "Language"},
};

const QString kTsDir = QStringLiteral(HEXAMILL_SOURCE_DIR "/translations/");

QStringList menuTitles(const MainWindow &w)
{
    QStringList titles;
    for (const QAction *a : w.menuBar()->actions())
        titles << a->text();
    return titles;
}

/// Every text of the window the language switch must reach, in a fixed order.
QStringList snapshot(const MainWindow &w)
{
    QStringList texts;
    for (const QAction *a : w.findChildren<QAction *>()) {
        if (a->menu())
            texts << a->menu()->title();
        texts << a->text() << a->statusTip();
    }
    for (const QDockWidget *d : w.findChildren<QDockWidget *>())
        texts << d->windowTitle();
    for (const QToolBar *t : w.findChildren<QToolBar *>())
        texts << t->windowTitle();
    for (const QLabel *l : w.findChildren<QLabel *>())
        texts << l->text() << l->toolTip();
    for (const QAbstractButton *b : w.findChildren<QAbstractButton *>())
        texts << b->text() << b->toolTip();
    for (const QGroupBox *g : w.findChildren<QGroupBox *>())
        texts << g->title();
    for (const QLineEdit *e : w.findChildren<QLineEdit *>())
        texts << e->placeholderText();
    for (const QComboBox *c : w.findChildren<QComboBox *>())
        for (int i = 0; i < c->count(); ++i)
            texts << c->itemText(i);
    for (const QTabWidget *t : w.findChildren<QTabWidget *>())
        for (int i = 0; i < t->count(); ++i)
            texts << t->tabText(i);
    for (const QTableWidget *t : w.findChildren<QTableWidget *>()) {
        for (int c = 0; c < t->columnCount(); ++c)
            texts << t->horizontalHeaderItem(c)->text();
        for (int r = 0; r < t->rowCount(); ++r)
            texts << t->verticalHeaderItem(r)->text();
    }
    for (const QTableView *v : w.findChildren<QTableView *>())
        if (v->model())
            for (int c = 0; c < v->model()->columnCount(); ++c)
                texts << v->model()->headerData(c, Qt::Horizontal).toString();
    return texts;
}

/// The actions of `actions` that share a keyboard accelerator (Alt+letter) with an earlier one.
QStringList acceleratorClashes(const QList<QAction *> &actions)
{
    QHash<int, QString> seen;
    QStringList clashes;
    for (const QAction *a : actions) {
        if (a->isSeparator() || a->text().isEmpty())
            continue;
        const QKeySequence mnemonic = QKeySequence::mnemonic(a->text());
        if (mnemonic.isEmpty())
            continue;
        const int key = mnemonic[0].toCombined();
        if (seen.contains(key))
            clashes << seen.value(key) + QStringLiteral(" / ") + a->text();
        else
            seen.insert(key, a->text());
    }
    return clashes;
}

/// The source texts of a .ts file that its translation changes (non-plural entries).
QSet<QString> translatedSources(const QString &tsFile)
{
    QSet<QString> sources;
    QFile f(tsFile);
    if (!f.open(QIODevice::ReadOnly))
        return sources;
    QXmlStreamReader xml(&f);
    QString source;
    bool numerus = false;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QLatin1String("message"))
            numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        else if (xml.name() == QLatin1String("source"))
            source = xml.readElementText();
        else if (xml.name() == QLatin1String("translation") && !numerus) {
            const QString translation = xml.readElementText();
            if (!translation.isEmpty() && translation != source)
                sources.insert(source);
        }
    }
    return sources;
}

/// Delivers the QEvent::LanguageChange that installing translators posts to the windows.
void deliverLanguageChange()
{
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
    QCoreApplication::processEvents();
}

} // namespace

class TestTranslations : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();
    void embeddedFilesLoad_data();
    void embeddedFilesLoad();
    void keyStringsTranslated_data();
    void keyStringsTranslated();
    void pluralForms();
    void englishPlurals();
    void unknownLocaleGetsEnglish();
    void mainWindowShowsTranslatedMenus_data();
    void mainWindowShowsTranslatedMenus();
    void liveSwitchRetranslatesEverything();
    void menuAcceleratorsAreUnique_data();
    void menuAcceleratorsAreUnique();
    void preferencesOffersTheLanguages();
    void standardDialogsTranslated_data();
    void standardDialogsTranslated();
    void qtCatalogueFoldersIncludeTheBundle();
};

void TestTranslations::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_translations"));
}

void TestTranslations::cleanup()
{
    installTranslations(QStringLiteral("en"));
    deliverLanguageChange();
}

void TestTranslations::embeddedFilesLoad_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("German") << QStringLiteral("de");
    QTest::newRow("Indonesian") << QStringLiteral("id");
    QTest::newRow("English plurals") << QStringLiteral("en");
}

void TestTranslations::embeddedFilesLoad()
{
    QFETCH(QString, language);
    QTranslator t;
    QVERIFY(t.load(QStringLiteral(":/i18n/hexamill_%1.qm").arg(language)));
    QVERIFY(!t.isEmpty());
    QVERIFY2(t.language().startsWith(language), qPrintable(t.language()));
    QCOMPARE(installTranslations(language), language);
}

void TestTranslations::keyStringsTranslated_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("menuFile");
    QTest::newRow("German") << QStringLiteral("de") << QStringLiteral("&Datei");
    QTest::newRow("Indonesian") << QStringLiteral("id") << QStringLiteral("&Berkas");
}

void TestTranslations::keyStringsTranslated()
{
    QFETCH(QString, language);
    QFETCH(QString, menuFile);
    QTranslator t;
    QVERIFY(t.load(QStringLiteral(":/i18n/hexamill_%1.qm").arg(language)));
    QCOMPARE(t.translate("hexamill::ui::MainWindow", "&File"), menuFile);
    for (const Key &k : kKeyStrings) {
        const QString translated = t.translate(k.context, k.source, k.comment);
        // An empty result: the .qm has no entry for it.
        QVERIFY2(!translated.isEmpty(), k.source);
        if (language != QLatin1String(k.sameIn))
            QVERIFY2(translated != QString::fromUtf8(k.source), k.source);
    }
    // Markup and placeholders survive.
    const QString status = t.translate("hexamill::ui::MainWindow",
                                       "<span style='color:#2a8a3a'>valid</span> · cycle %1");
    QVERIFY(status.startsWith(QLatin1String("<span style='color:#2a8a3a'>")));
    QVERIFY(status.contains(QLatin1String("%1")));
}

void TestTranslations::pluralForms()
{
    QTranslator de, id;
    QVERIFY(de.load(QStringLiteral(":/i18n/hexamill_de.qm")));
    QVERIFY(id.load(QStringLiteral(":/i18n/hexamill_id.qm")));
    const char *context = "hexamill::ui::DiagnosticsPanel";
    // German has two forms, Indonesian one.
    QCOMPARE(de.translate(context, "%n warning(s)", nullptr, 1), QStringLiteral("%n Warnung"));
    QCOMPARE(de.translate(context, "%n warning(s)", nullptr, 3), QStringLiteral("%n Warnungen"));
    QCOMPARE(id.translate(context, "%n warning(s)", nullptr, 1),
             id.translate(context, "%n warning(s)", nullptr, 3));
    QVERIFY(!id.translate(context, "%n warning(s)", nullptr, 3).isEmpty());

    // Through the application, as the panels call it.
    installTranslations(QStringLiteral("de"));
    QCOMPARE(DiagnosticsPanel::tr("%n warning(s)", nullptr, 1), QStringLiteral("1 Warnung"));
    QCOMPARE(DiagnosticsPanel::tr("%n warning(s)", nullptr, 2), QStringLiteral("2 Warnungen"));
}

void TestTranslations::englishPlurals()
{
    QCOMPARE(installTranslations(QStringLiteral("en")), QStringLiteral("en"));
    QCOMPARE(DiagnosticsPanel::tr("%n error(s)", nullptr, 1), QStringLiteral("1 error"));
    QCOMPARE(DiagnosticsPanel::tr("%n error(s)", nullptr, 4), QStringLiteral("4 errors"));
    QCOMPARE(MainWindow::tr("&File"), QStringLiteral("&File"));
}

void TestTranslations::unknownLocaleGetsEnglish()
{
    QCOMPARE(installTranslations(QStringLiteral("fr")), QStringLiteral("en"));
    QCOMPARE(MainWindow::tr("&File"), QStringLiteral("&File"));
    QCOMPARE(DiagnosticsPanel::tr("%n note(s)", nullptr, 1), QStringLiteral("1 note"));
    // A regional variant finds its language.
    QCOMPARE(installTranslations(QStringLiteral("de_AT")), QStringLiteral("de"));
    QCOMPARE(MainWindow::tr("&File"), QStringLiteral("&Datei"));
}

void TestTranslations::mainWindowShowsTranslatedMenus_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QStringList>("titles");
    QTest::newRow("German") << QStringLiteral(
        "de") << QStringList{QStringLiteral("&Datei"),    QStringLiteral("&Bearbeiten"),
                             QStringLiteral("&Programm"), QStringLiteral("&Maschine"),
                             QStringLiteral("&Ansicht"),  QStringLiteral("&Hilfe")};
    QTest::newRow("Indonesian") << QStringLiteral(
        "id") << QStringList{QStringLiteral("&Berkas"),   QStringLiteral("&Sunting"),
                             QStringLiteral("&Program"),  QStringLiteral("&Mesin"),
                             QStringLiteral("&Tampilan"), QStringLiteral("Ba&ntuan")};
    QTest::newRow("English") << QStringLiteral("en")
                             << QStringList{QStringLiteral("&File"),    QStringLiteral("&Edit"),
                                            QStringLiteral("&Program"), QStringLiteral("&Machine"),
                                            QStringLiteral("&View"),    QStringLiteral("&Help")};
}

void TestTranslations::mainWindowShowsTranslatedMenus()
{
    QFETCH(QString, language);
    QFETCH(QStringList, titles);
    installTranslations(language);
    deliverLanguageChange();
    MainWindow w;
    QCOMPARE(menuTitles(w), titles);
}

void TestTranslations::liveSwitchRetranslatesEverything()
{
    MainWindow w;
    const QStringList english = snapshot(w);
    QCOMPARE(menuTitles(w).constFirst(), QStringLiteral("&File"));

    QCOMPARE(installTranslations(QStringLiteral("de")), QStringLiteral("de"));
    deliverLanguageChange();
    QCOMPARE(menuTitles(w).constFirst(), QStringLiteral("&Datei"));
    QCOMPARE(w.runControls()->cycleStart()->text(), RunControls::tr("Cycle &Start"));
    QVERIFY(w.runControls()->cycleStart()->text() != QLatin1String("Cycle &Start"));
    QCOMPARE(w.diagnosticsPanel()->model()->headerData(DiagnosticsModel::SeverityColumn,
                                                       Qt::Horizontal, Qt::DisplayRole),
             QVariant(DiagnosticsModel::tr("Severity")));
    QCOMPARE(w.diagnosticsPanel()->summaryText(), DiagnosticsPanel::tr("No program loaded."));
    QCOMPARE(w.dro()->stateText(), DroPanel::tr("Idle", "machine state before the first status"));
    const QStringList german = snapshot(w);
    QCOMPARE(german.size(), english.size());

    // Nothing the German file translates may still be English after the switch.
    const QSet<QString> translatable = translatedSources(kTsDir + QStringLiteral("hexamill_de.ts"));
    QVERIFY(translatable.size() > 100);
    QStringList missed;
    int changed = 0;
    for (qsizetype i = 0; i < english.size(); ++i) {
        if (german[i] != english[i])
            ++changed;
        else if (translatable.contains(english[i]))
            missed << english[i];
    }
    QVERIFY2(missed.isEmpty(), qPrintable(missed.join(QLatin1String(" | "))));
    QVERIFY2(changed > 80, qPrintable(QString::number(changed)));

    // Indonesian, then back to English: the same texts as before the switches.
    installTranslations(QStringLiteral("id"));
    deliverLanguageChange();
    QCOMPARE(menuTitles(w).constFirst(), QStringLiteral("&Berkas"));
    installTranslations(QStringLiteral("en"));
    deliverLanguageChange();
    const QStringList again = snapshot(w);
    QCOMPARE(again.size(), english.size());
    for (qsizetype i = 0; i < english.size(); ++i)
        QCOMPARE(again[i], english[i]);
}

void TestTranslations::menuAcceleratorsAreUnique_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("English") << QStringLiteral("en");
    QTest::newRow("German") << QStringLiteral("de");
    QTest::newRow("Indonesian") << QStringLiteral("id");
}

void TestTranslations::menuAcceleratorsAreUnique()
{
    QFETCH(QString, language);
    installTranslations(language);
    deliverLanguageChange();
    MainWindow w;
    QStringList clashes = acceleratorClashes(w.menuBar()->actions());
    int menus = 0;
    for (const QAction *top : w.menuBar()->actions()) {
        QVERIFY2(!QKeySequence::mnemonic(top->text()).isEmpty(), qPrintable(top->text()));
        ++menus;
        for (const QMenu *m :
             top->menu()->findChildren<QMenu *>(QString(), Qt::FindDirectChildrenOnly))
            clashes += acceleratorClashes(m->actions());
        clashes += acceleratorClashes(top->menu()->actions());
    }
    QCOMPARE(menus, 6);
    QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join(QLatin1String(" | "))));
}

void TestTranslations::preferencesOffersTheLanguages()
{
    installTranslations(QStringLiteral("de"));
    PreferencesDialog d;
    QComboBox *box = d.languageBox();
    QCOMPARE(box->count(), 4);
    QCOMPARE(box->itemData(0).toString(), QString());
    QVERIFY(box->itemText(0).startsWith(QLatin1String("System")));
    QCOMPARE(box->itemText(1), QStringLiteral("English"));
    QCOMPARE(box->itemText(2), QStringLiteral("Deutsch"));
    QCOMPARE(box->itemText(3), QStringLiteral("Bahasa Indonesia"));
    QCOMPARE(box->itemData(1).toString(), QStringLiteral("en"));
    QCOMPARE(box->itemData(2).toString(), QStringLiteral("de"));
    QCOMPARE(box->itemData(3).toString(), QStringLiteral("id"));
    QCOMPARE(d.windowTitle(), QStringLiteral("Einstellungen"));

    // Accepting stores the choice the application starts with.
    box->setCurrentIndex(3);
    d.accept();
    QCOMPARE(PreferencesDialog::language(), QStringLiteral("id"));
    QCOMPARE(installTranslations(PreferencesDialog::language()), QStringLiteral("id"));
    box->setCurrentIndex(0);
    d.accept();
    QCOMPARE(PreferencesDialog::language(), QString());
}

void TestTranslations::standardDialogsTranslated_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("catalogue");   // the file that must be installed for it
    QTest::addColumn<QStringList>("buttons"); // Save, Discard, Cancel
    QTest::addColumn<QString>("filesOfType");
    // German: Qt's qtbase_de.qm (Debian: qt6-translations-l10n, a test dependency).
    QTest::newRow("German") << QStringLiteral("de")
                            << QLibraryInfo::path(QLibraryInfo::TranslationsPath)
                                   + QStringLiteral("/qtbase_de.qm")
                            << QStringList{QStringLiteral("Speichern"), QStringLiteral("Verwerfen"),
                                           QStringLiteral("Abbrechen")}
                            << QStringLiteral("Dateien des Typs:");
    // Indonesian: Qt has no qtbase_id.qm; HexaMill's translations/hexamill_qt_id.ts.
    QTest::newRow("Indonesian") << QStringLiteral("id")
                                << QStringLiteral(":/i18n/hexamill_qt_id.qm")
                                << QStringList{QStringLiteral("Simpan"), QStringLiteral("Buang"),
                                               QStringLiteral("Batal")}
                                << QStringLiteral("Jenis berkas:");
}

void TestTranslations::standardDialogsTranslated()
{
    QFETCH(QString, language);
    QFETCH(QString, catalogue);
    QFETCH(QStringList, buttons);
    QFETCH(QString, filesOfType);
    QVERIFY2(QFile::exists(catalogue), qPrintable(catalogue + QStringLiteral(" is missing")));
    QCOMPARE(installTranslations(language), language);
    QVERIFY2(installedTranslationFiles().contains(catalogue),
             qPrintable(installedTranslationFiles().join(QLatin1String(", "))));

    QMessageBox box(QMessageBox::Question, QString(), QString(),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    const QStringList shown{box.button(QMessageBox::Save)->text(),
                            box.button(QMessageBox::Discard)->text(),
                            box.button(QMessageBox::Cancel)->text()};
    QCOMPARE(shown, buttons);
    QVERIFY2(translationReport().contains(QStringLiteral("standard buttons: ")
                                          + buttons.join(QLatin1String(" | "))),
             qPrintable(translationReport()));

    // Qt's own (non-native) file dialog.
    QFileDialog dialog;
    dialog.setOption(QFileDialog::DontUseNativeDialog);
    dialog.show();
    auto *typeLabel = dialog.findChild<QLabel *>(QStringLiteral("fileTypeLabel"));
    QVERIFY(typeLabel);
    QCOMPARE(typeLabel->text(), filesOfType);
}

void TestTranslations::qtCatalogueFoldersIncludeTheBundle()
{
    // Qt's own folder first, then the AppImage's layout beside the executable.
    const QStringList folders = qtTranslationFolders();
    QCOMPARE(folders.value(0), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    QVERIFY(folders.contains(QDir::cleanPath(QCoreApplication::applicationDirPath()
                                             + QStringLiteral("/../share/qt6/translations"))));
}

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
