#include "ui/program_session.h"

#include "hexamill/kinematics/machine_check.h"
#include "ui/analysis.h"
#include "ui/settings/tool_table.h"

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

QString workOffsetKey(const QString &machineFile)
{
    return QStringLiteral("machine/%1/workOffset").arg(machineKey(machineFile));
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
    // The offset's axes the settings do not hold stay as they are (zero).
    const QVariantList wo = QSettings().value(workOffsetKey(file)).toList();
    for (int i = 0; i < 6 && i < wo.size(); ++i)
        m_workOffset[std::size_t(i)] = wo[i].toDouble();
    m_tools = loadToolTable(toolTablePath(file));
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
    m_workOffset = {};
    loadMachineSettings(file);
    m_runLoaded = false;
}

QStringList ProgramSession::recentMachineFiles()
{
    return QSettings().value(QStringLiteral("machine/recent")).toStringList();
}

void ProgramSession::setWorkOffset(const gcode::Position &offset)
{
    m_workOffset = offset;
    QVariantList v;
    for (double x : offset)
        v << x;
    QSettings().setValue(workOffsetKey(m_machineFile), v);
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
    input.workOffset = m_workOffset;
    input.tools = m_tools;
    input.strict = m_strict;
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
