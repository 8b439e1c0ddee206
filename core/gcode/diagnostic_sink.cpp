#include "gcode/diagnostic_sink.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hexamill::gcode {

DiagnosticSink::DiagnosticSink(std::vector<Diagnostic> &out, std::string fileName,
                               std::size_t maxDiagnostics)
    : m_out(out)
    , m_fileName(std::move(fileName))
    , m_mainFile(m_fileName)
    , m_max(maxDiagnostics)
{}

void DiagnosticSink::report(Severity severity, std::string_view code, std::uint32_t line,
                            std::uint32_t column, std::string message)
{
    if (severity == Severity::Error)
        ++m_errors;
    if (m_out.size() >= m_max) {
        if (m_dropped == 0) {
            m_firstDroppedLine = line;
            m_firstDroppedColumn = column;
        }
        ++m_dropped;
        m_droppedError = m_droppedError || severity == Severity::Error;
        return;
    }
    Diagnostic d;
    d.file = m_fileName;
    d.line = line;
    d.column = column;
    d.severity = severity;
    d.code = std::string(code);
    d.message = std::move(message);
    m_out.push_back(std::move(d));
}

void DiagnosticSink::rollback(const Mark &mark)
{
    if (m_out.size() > mark.size)
        m_out.resize(mark.size);
    m_errors = mark.errors;
    m_dropped = mark.dropped;
    m_droppedError = mark.droppedError;
}

void DiagnosticSink::finish()
{
    // The lexer and the interpreter both report on a line: list them in reading order.
    // The program's own first, then those of its subroutine files, each by name.
    std::stable_sort(m_out.begin(), m_out.end(), [&](const Diagnostic &a, const Diagnostic &b) {
        const bool aMain = a.file == m_mainFile, bMain = b.file == m_mainFile;
        if (aMain != bMain)
            return aMain;
        if (!aMain && a.file != b.file)
            return a.file < b.file;
        return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    if (m_dropped == 0)
        return;
    Diagnostic d;
    d.file = m_mainFile;
    d.line = m_firstDroppedLine;
    d.column = m_firstDroppedColumn;
    d.severity = m_droppedError ? Severity::Error : Severity::Warning;
    d.code = std::string(code::kTooManyDiagnostics);
    d.message = std::to_string(m_dropped) + " more diagnostics from this line on were not listed"
                + (m_droppedError ? " (errors among them)." : ".");
    m_out.push_back(std::move(d));
    m_dropped = 0;
}

} // namespace hexamill::gcode
