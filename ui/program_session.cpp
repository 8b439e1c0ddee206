#include "ui/program_session.h"

#include "hexamill/kinematics/machine_check.h"
#include "ui/analysis.h"
#include "ui/format.h"
#include "ui/settings/tool_table.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QSettings>
#include <QVariantList>

namespace hexamill::ui {

namespace {

constexpr int kMaxRecentMachines = 10;

/// The settings group of a machine file (the built-in machine has its own).
QString machineKey(const QString &file)
{
    return file.isEmpty() ? QStringLiteral("builtin")
                          : QString::fromLatin1(file.toUtf8().toHex().left(60));
}

/// Before the Work Offsets page the settings held G54 alone under this key.
QString oldWorkOffsetKey(const QString &machineFile)
{
    return QStringLiteral("machine/%1/workOffset").arg(machineKey(machineFile));
}

/// The offset table: G54 ... G59.3 then G92, six numbers each.
QString workOffsetsKey(const QString &machineFile)
{
    return QStringLiteral("machine/%1/workOffsets").arg(machineKey(machineFile));
}

QVariantList positionToList(const gcode::Position &p)
{
    QVariantList v;
    for (double x : p)
        v << x;
    return v;
}

/// The axes `v` does not hold stay zero.
gcode::Position positionFromList(const QVariantList &v)
{
    gcode::Position p{};
    for (int i = 0; i < 6 && i < v.size(); ++i)
        p[std::size_t(i)] = v[i].toDouble();
    return p;
}

} // namespace

ProgramSession::ProgramSession(QObject *parent)
    : QObject(parent)
    , m_machine(defaultMachine())
{}

ProgramSession::~ProgramSession() = default;

void ProgramSession::restore()
{
    QSettings s;
    m_strict = s.value(QStringLiteral("program/strict"), false).toBool();
    const QString machineFile = s.value(QStringLiteral("machine/file")).toString();
    if (!machineFile.isEmpty()) {
        const MachineLoadResult r = loadMachineFile(machineFile.toStdString());
        if (r.ok()) {
            m_machine = *r.machine;
            m_machineFile = machineFile;
        }
    }
    loadMachineSettings(m_machineFile);
}

void ProgramSession::loadMachineSettings(const QString &file)
{
    QSettings s;
    m_table = {};
    m_g92 = {};
    const QVariantList table = s.value(workOffsetsKey(file)).toList();
    if (table.isEmpty()) {
        m_table[0] = positionFromList(s.value(oldWorkOffsetKey(file)).toList());
    } else {
        for (int i = 0; i < 9 && i < table.size(); ++i)
            m_table[std::size_t(i)] = positionFromList(table[i].toList());
        if (table.size() > 9)
            m_g92 = positionFromList(table[9].toList());
    }
    m_tools = loadToolTable(toolTablePath(file));
    setProgram(m_programPath);
}

void ProgramSession::setMachine(const MachineModel &machine, const QString &file)
{
    m_machine = machine;
    m_machineFile = file;
    if (!file.isEmpty()) {
        QSettings s;
        QStringList machines = s.value(QStringLiteral("machine/recent")).toStringList();
        machines.removeAll(file);
        machines.prepend(file);
        while (machines.size() > kMaxRecentMachines)
            machines.removeLast();
        s.setValue(QStringLiteral("machine/recent"), machines);
    }
    QSettings().setValue(QStringLiteral("machine/file"), file);
    loadMachineSettings(file);
    m_runLoaded = false;
}

QStringList ProgramSession::recentMachineFiles()
{
    return QSettings().value(QStringLiteral("machine/recent")).toStringList();
}

ProgramSession::WorkOffsets ProgramSession::workOffsets() const
{
    WorkOffsets offsets = m_table;
    if (m_placement)
        offsets[0] = *m_placement;
    return offsets;
}

void ProgramSession::setWorkOffset(const gcode::Position &offset)
{
    WorkOffsets offsets = workOffsets();
    offsets[0] = offset;
    setWorkOffsets(offsets, m_g92);
}

void ProgramSession::setWorkOffsets(const WorkOffsets &offsets, const gcode::Position &g92)
{
    if (m_placement) {
        // G54 is the open program's placement: an edit of it changes what is stored with the
        // program, the machine's own G54 stays for the other programs.
        const gcode::Position own = m_table[0];
        setProgramPlacement(offsets[0]);
        m_table = offsets;
        m_table[0] = own;
    } else {
        m_table = offsets;
    }
    m_g92 = g92;
    QVariantList v;
    for (const gcode::Position &p : m_table)
        v << QVariant(positionToList(p));
    v << QVariant(positionToList(m_g92));
    QSettings().setValue(workOffsetsKey(m_machineFile), v);
}

QString ProgramSession::systemName(int index)
{
    return coordSystemName(index);
}

QString ProgramSession::placementKey(const QString &machineFile, const QString &programPath)
{
    // Keyed by the program's canonical path (hashed: any length, any characters) under the
    // machine: a placement is where the part sits on this machine.
    const QByteArray hash
        = QCryptographicHash::hash(programPath.toUtf8(), QCryptographicHash::Sha1).toHex();
    return QStringLiteral("machine/%1/placement/%2")
        .arg(machineKey(machineFile), QString::fromLatin1(hash));
}

bool ProgramSession::setProgram(const QString &path)
{
    // Why QSettings and not a sidecar file beside the program: the program's folder may be
    // read-only (a CAM output share, a USB stick, the examples), a sidecar would be copied
    // with the program to another machine where the placement is wrong, and CAM tools
    // overwrite their output folder. The cost: a program moved or renamed loses its
    // placement (the operator places it again).
    const QString canonical = path.isEmpty() ? QString() : QFileInfo(path).canonicalFilePath();
    m_programPath = canonical.isEmpty() ? path : canonical;
    m_placement.reset();
    m_stock.reset();
    if (m_programPath.isEmpty())
        return false;
    loadProgramStock();
    const QVariant stored = QSettings().value(placementKey(m_machineFile, m_programPath));
    if (!stored.isValid())
        return false;
    m_placement = positionFromList(stored.toList());
    return true;
}

void ProgramSession::setProgramPlacement(const gcode::Position &offset)
{
    m_placement = offset;
    if (!m_programPath.isEmpty())
        QSettings().setValue(placementKey(m_machineFile, m_programPath), positionToList(offset));
}

QString ProgramSession::stockKey(const QString &programPath)
{
    // The stock belongs to the program (its work coordinates), not to a machine.
    const QByteArray hash
        = QCryptographicHash::hash(programPath.toUtf8(), QCryptographicHash::Sha1).toHex();
    return QStringLiteral("program/stock/%1").arg(QString::fromLatin1(hash));
}

void ProgramSession::loadProgramStock()
{
    const QVariantList v = QSettings().value(stockKey(m_programPath)).toList();
    if (v.size() != 6)
        return;
    validate::StockBox box;
    for (int i = 0; i < 3; ++i) {
        box.min[i] = v[i].toDouble();
        box.max[i] = v[i + 3].toDouble();
    }
    if (box.valid()) // (a damaged entry is ignored)
        m_stock = box;
}

void ProgramSession::setProgramStock(const std::optional<validate::StockBox> &stock)
{
    m_stock = stock && stock->valid() ? stock : std::nullopt;
    if (m_programPath.isEmpty())
        return;
    if (!m_stock) {
        QSettings().remove(stockKey(m_programPath));
        return;
    }
    QVariantList v;
    for (int i = 0; i < 3; ++i)
        v << m_stock->min[i];
    for (int i = 0; i < 3; ++i)
        v << m_stock->max[i];
    QSettings().setValue(stockKey(m_programPath), v);
}

bool ProgramSession::setTools(const gcode::ToolTable &tools, QString *error)
{
    const bool saved = saveToolTable(toolTablePath(m_machineFile), tools, error);
    m_tools = tools;
    return saved;
}

void ProgramSession::setStrict(bool on)
{
    m_strict = on;
    QSettings().setValue(QStringLiteral("program/strict"), on);
}

void ProgramSession::fillInput(AnalysisInput &input) const
{
    input.machine = m_machine;
    input.workOffsets = workOffsets();
    input.g92 = m_g92;
    input.tools = m_tools;
    input.strict = m_strict;
    input.operatorStock = m_stock;
}

void ProgramSession::setResult(std::shared_ptr<const AnalysisResult> result)
{
    m_result = std::move(result);
    m_analysedRevision = m_requestedRevision;
}

std::shared_ptr<const motion::Trajectory> ProgramSession::trajectory() const
{
    return m_result ? trajectoryOf(*m_result) : nullptr;
}

std::shared_ptr<const motion::Trajectory> ProgramSession::trajectoryOf(const AnalysisResult &result)
{
    return result.trajectory;
}

const Diagnostic *ProgramSession::firstError() const
{
    if (!m_result)
        return nullptr;
    for (const Diagnostic &d : m_result->report.diagnostics)
        if (d.severity == Severity::Error)
            return &d;
    return nullptr;
}

ProgramSession::Readiness ProgramSession::readiness(bool analysing) const
{
    if (!m_result && !analysing)
        return Readiness::NoProgram;
    if (analysing)
        return Readiness::Validating;
    if (m_analysedRevision != m_textRevision)
        return Readiness::Edited;
    if (!m_result->report.valid())
        return Readiness::Invalid;
    if (!m_runLoaded)
        return Readiness::NotLoaded;
    return Readiness::Ready;
}

} // namespace hexamill::ui
