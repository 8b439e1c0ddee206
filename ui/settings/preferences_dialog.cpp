#include "ui/settings/preferences_dialog.h"

#include "ui/application.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStyle>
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

namespace {

const QString kSubroutineKey = QStringLiteral("gcode/subroutinePath");

} // namespace

QStringList PreferencesDialog::subroutineFolders()
{
    return QSettings().value(kSubroutineKey).toStringList();
}

std::vector<std::string> PreferencesDialog::subroutinePath()
{
    std::vector<std::string> path;
    for (const QString &folder : subroutineFolders())
        if (!folder.isEmpty())
            path.push_back(QFile::encodeName(QDir::toNativeSeparators(folder)).toStdString());
    return path;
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
    l->addWidget(createSubroutineBox(), 1);
    l->addWidget(buttons);
}

QWidget *PreferencesDialog::createSubroutineBox()
{
    auto *box = new QGroupBox(tr("Subroutine folders"), this);
    auto *note = new QLabel(tr("Where <tt>o&lt;name&gt; call</tt> looks for <tt>name.ngc</tt> "
                               "when the program does not define the subroutine itself: the "
                               "program's own folder first, then these folders from the top "
                               "(drag to reorder)."),
                            box);
    note->setWordWrap(true);
    m_folders = new QListWidget(box);
    m_folders->setDragDropMode(QAbstractItemView::InternalMove);
    m_folders->setSelectionMode(QAbstractItemView::SingleSelection);
    for (const QString &folder : subroutineFolders())
        addSubroutineFolder(folder);
    auto *add = new QPushButton(tr("Add…", "add a subroutine folder"), box);
    auto *remove = new QPushButton(tr("Remove", "remove the selected subroutine folder"), box);
    remove->setEnabled(false);
    connect(m_folders, &QListWidget::currentRowChanged, remove,
            [remove](int row) { remove->setEnabled(row >= 0); });
    connect(add, &QPushButton::clicked, this, [this] {
        const QString folder
            = QFileDialog::getExistingDirectory(this, tr("Subroutine folder"), QDir::homePath());
        if (!folder.isEmpty())
            addSubroutineFolder(folder);
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        if (m_folders->currentRow() >= 0)
            delete m_folders->takeItem(m_folders->currentRow());
    });
    auto *buttons = new QVBoxLayout;
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch(1);
    auto *row = new QHBoxLayout;
    row->addWidget(m_folders, 1);
    row->addLayout(buttons);
    auto *l = new QVBoxLayout(box);
    l->addWidget(note);
    l->addLayout(row);
    return box;
}

bool PreferencesDialog::addSubroutineFolder(const QString &folder)
{
    const QString clean = QDir::cleanPath(folder.trimmed());
    if (clean.isEmpty() || listedSubroutineFolders().contains(clean))
        return false;
    m_folders->addItem(clean);
    markMissingFolders();
    return true;
}

QStringList PreferencesDialog::listedSubroutineFolders() const
{
    QStringList folders;
    for (int r = 0; r < m_folders->count(); ++r)
        folders << m_folders->item(r)->text();
    return folders;
}

void PreferencesDialog::markMissingFolders()
{
    for (int r = 0; r < m_folders->count(); ++r) {
        QListWidgetItem *item = m_folders->item(r);
        const bool missing = !QFileInfo(item->text()).isDir();
        item->setIcon(missing ? style()->standardIcon(QStyle::SP_MessageBoxWarning) : QIcon());
        item->setToolTip(missing ? tr("This folder does not exist (now): it is searched all "
                                      "the same")
                                 : QString());
    }
}

void PreferencesDialog::accept()
{
    QSettings s;
    s.setValue(QStringLiteral("ui/language"), m_language->currentData());
    s.setValue(QStringLiteral("ui/inches"), m_units->currentData());
    s.setValue(QStringLiteral("ui/chartRateHz"), m_rate->value());
    s.setValue(kSubroutineKey, listedSubroutineFolders());
    QDialog::accept();
}

} // namespace hexamill::ui
