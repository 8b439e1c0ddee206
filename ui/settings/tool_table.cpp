#include "ui/settings/tool_table.h"

#include "hexamill/gcode/tool_table.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hexamill::ui {

QString toolTablePath(const QString &machineFile)
{
    if (!machineFile.isEmpty()) {
        const QFileInfo fi(machineFile);
        return fi.dir().filePath(fi.completeBaseName() + QStringLiteral(".tools.json"));
    }
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation);
    return QDir(dir).filePath(QStringLiteral("paper.tools.json"));
}

gcode::ToolTable loadToolTable(const QString &path, QString *error)
{
    gcode::ToolTable tools;
    QFile f(path);
    if (!f.exists())
        return tools;
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QCoreApplication::translate("hexamill::ui::ToolTableDialog",
                                                 "Cannot read the tool table %1")
                         .arg(path);
        return tools;
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        if (error)
            *error = QCoreApplication::translate("hexamill::ui::ToolTableDialog",
                                                 "The tool table %1 is not valid JSON: %2")
                         .arg(path, pe.errorString());
        return tools;
    }
    for (const QJsonValue v : doc.object().value(QStringLiteral("tools")).toArray()) {
        const QJsonObject o = v.toObject();
        const int n = o.value(QStringLiteral("number")).toInt(-1);
        if (n < 0)
            continue;
        gcode::ToolEntry e;
        e.lengthMm = o.value(QStringLiteral("lengthMm")).toDouble();
        e.diameterMm = o.value(QStringLiteral("diameterMm")).toDouble();
        e.description = o.value(QStringLiteral("description")).toString().toStdString();
        tools[n] = e;
    }
    return tools;
}

bool saveToolTable(const QString &path, const gcode::ToolTable &tools, QString *error)
{
    QJsonArray arr;
    for (const auto &[n, e] : tools)
        arr.append(
            QJsonObject{{QStringLiteral("number"), n},
                        {QStringLiteral("lengthMm"), e.lengthMm},
                        {QStringLiteral("diameterMm"), e.diameterMm},
                        {QStringLiteral("description"), QString::fromStdString(e.description)}});
    QDir().mkpath(QFileInfo(path).absolutePath());
    QSaveFile f(path);
    const QByteArray bytes
        = QJsonDocument(QJsonObject{{QStringLiteral("format"), QStringLiteral("hexamill-tools")},
                                    {QStringLiteral("version"), 1},
                                    {QStringLiteral("tools"), arr}})
              .toJson();
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (error)
            *error = QCoreApplication::translate("hexamill::ui::ToolTableDialog",
                                                 "Cannot save the tool table %1: %2")
                         .arg(path, f.errorString());
        return false;
    }
    return true;
}

ToolTableDialog::ToolTableDialog(const gcode::ToolTable &tools, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Tool table"));
    m_table = new QTableWidget(0, 4, this);
    m_table->setHorizontalHeaderLabels({tr("Tool", "table header: tool number"), tr("Length [mm]"),
                                        tr("Diameter [mm]"), tr("Description")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    for (const auto &[n, e] : tools)
        addRow(n, e);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto *add = buttons->addButton(tr("Add tool"), QDialogButtonBox::ActionRole);
    auto *remove = buttons->addButton(tr("Remove", "remove the selected tool"),
                                      QDialogButtonBox::ActionRole);
    connect(add, &QPushButton::clicked, this, [this] {
        int next = 1;
        for (int r = 0; r < m_table->rowCount(); ++r)
            next = std::max(next, m_table->item(r, 0)->text().toInt() + 1);
        addRow(next, {});
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        if (m_table->currentRow() >= 0)
            m_table->removeRow(m_table->currentRow());
    });
    auto *importButton = buttons->addButton(tr("Import .tbl…", "import a LinuxCNC tool table file"),
                                            QDialogButtonBox::ActionRole);
    auto *exportButton = buttons->addButton(
        tr("Export .tbl…", "export as a LinuxCNC tool table file"), QDialogButtonBox::ActionRole);
    importButton->setToolTip(tr("Replace the table with the tools of a LinuxCNC tool table "
                                "(T, Z as the length, D and the remark; lengths in mm)"));
    exportButton->setToolTip(tr("Save the table as a LinuxCNC tool table (lengths in mm)"));
    const QString filter = tr("LinuxCNC tool tables (*.tbl);;All files (*)");
    connect(importButton, &QPushButton::clicked, this, [this, filter] {
        const QString path
            = QFileDialog::getOpenFileName(this, tr("Import tool table"), QString(), filter);
        if (path.isEmpty())
            return;
        QString problems;
        const bool imported = importTbl(path, &problems);
        if (!imported)
            QMessageBox::warning(this, tr("Import tool table"),
                                 tr("%1 was not imported; the table is unchanged:\n\n%2")
                                     .arg(QDir::toNativeSeparators(path), problems));
        else if (!problems.isEmpty())
            QMessageBox::information(this, tr("Import tool table"),
                                     tr("%n tool(s) imported from %1, with warnings:\n\n%2",
                                        nullptr, m_table->rowCount())
                                         .arg(QDir::toNativeSeparators(path), problems));
    });
    connect(exportButton, &QPushButton::clicked, this, [this, filter] {
        QString path = QFileDialog::getSaveFileName(this, tr("Export tool table"),
                                                    QStringLiteral("tool.tbl"), filter);
        if (path.isEmpty())
            return;
        if (QFileInfo(path).suffix().isEmpty())
            path += QStringLiteral(".tbl");
        QString error;
        if (!exportTbl(path, &error))
            QMessageBox::warning(this, tr("Export tool table"), error);
    });
    connect(buttons, &QDialogButtonBox::accepted, this, &ToolTableDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *l = new QVBoxLayout(this);
    l->addWidget(m_table);
    l->addWidget(buttons);
    resize(720, 380);
}

void ToolTableDialog::addRow(int number, const gcode::ToolEntry &e)
{
    const int r = m_table->rowCount();
    m_table->insertRow(r);
    m_table->setItem(r, 0, new QTableWidgetItem(QString::number(number)));
    m_table->setItem(r, 1, new QTableWidgetItem(QString::number(e.lengthMm, 'f', 3)));
    m_table->setItem(r, 2, new QTableWidgetItem(QString::number(e.diameterMm, 'f', 3)));
    m_table->setItem(r, 3, new QTableWidgetItem(QString::fromStdString(e.description)));
}

bool ToolTableDialog::importTbl(const QString &path, QString *problems)
{
    const gcode::ToolTableFile file = gcode::readToolTable(QFile::encodeName(path).toStdString());
    QStringList lines;
    for (const Diagnostic &d : file.diagnostics) {
        Diagnostic shown = d;
        shown.file = QDir::toNativeSeparators(QString::fromStdString(d.file)).toStdString();
        lines << QString::fromStdString(formatDiagnostic(shown));
    }
    const int kMaxShown = 20;
    if (lines.size() > kMaxShown) {
        const qsizetype more = lines.size() - kMaxShown;
        lines = lines.mid(0, kMaxShown);
        lines << tr("… and %n more", nullptr, int(more));
    }
    if (problems)
        *problems = lines.join(QLatin1Char('\n'));
    if (file.hasErrors())
        return false;
    if (file.tools.empty()) {
        if (problems && problems->isEmpty())
            *problems = tr("The file holds no tools.");
        return false;
    }
    m_table->setRowCount(0);
    for (const auto &[n, e] : file.tools)
        addRow(n, e);
    return true;
}

bool ToolTableDialog::exportTbl(const QString &path, QString *error) const
{
    // What is written is what OK would keep: rows that do not pass are not exported.
    if (const QStringList problems = rowProblems(); !problems.isEmpty()) {
        if (error)
            *error = tr("The table is not exported; correct these rows first:\n\n%1")
                         .arg(problems.join(QLatin1Char('\n')));
        return false;
    }
    const QByteArray bytes = QByteArray::fromStdString(gcode::writeToolTable(tools()));
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (error)
            *error = tr("Cannot write the tool table %1: %2")
                         .arg(QDir::toNativeSeparators(path), f.errorString());
        return false;
    }
    return true;
}

gcode::ToolTable ToolTableDialog::tools() const
{
    gcode::ToolTable t;
    for (int r = 0; r < m_table->rowCount(); ++r) {
        gcode::ToolEntry e;
        e.lengthMm = m_table->item(r, 1)->text().toDouble();
        e.diameterMm = m_table->item(r, 2)->text().toDouble();
        e.description
            = m_table->item(r, 3) ? m_table->item(r, 3)->text().toStdString() : std::string();
        t[m_table->item(r, 0)->text().toInt()] = e;
    }
    return t;
}

void ToolTableDialog::accept()
{
    const QStringList problems = rowProblems();
    if (!problems.isEmpty()) {
        QMessageBox::warning(this, tr("Tool table"), problems.join(QLatin1Char('\n')));
        return;
    }
    QDialog::accept();
}

QStringList ToolTableDialog::rowProblems() const
{
    QStringList problems;
    QSet<int> seen;
    for (int r = 0; r < m_table->rowCount(); ++r) {
        bool okN = false, okL = false, okD = false;
        const int n = m_table->item(r, 0)->text().toInt(&okN);
        const double l = m_table->item(r, 1)->text().toDouble(&okL);
        const double d = m_table->item(r, 2)->text().toDouble(&okD);
        if (!okN || n < 0 || n > 99999)
            problems << tr("Row %1: the tool number must be 0-99999").arg(r + 1);
        else if (seen.contains(n))
            problems << tr("Row %1: tool %2 is listed twice").arg(r + 1).arg(n);
        seen.insert(n);
        if (!okL || !std::isfinite(l) || std::abs(l) > 1000)
            problems << tr("Row %1: the length must be a number within ±1000 mm").arg(r + 1);
        if (!okD || !std::isfinite(d) || d < 0 || d > 1000)
            problems << tr("Row %1: the diameter must be within 0-1000 mm").arg(r + 1);
    }
    return problems;
}

} // namespace hexamill::ui
