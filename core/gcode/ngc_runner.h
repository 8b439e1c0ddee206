#pragma once

// The RS274/NGC language path (ARCHITECTURE.md §4.2): runs a program that uses parameters,
// expressions, O-word control flow or subroutine files. Plain lines are still read by the
// Lexer and executed by the Interpreter as in the one-pass path; language lines are compiled
// once (ngc_line.h) and evaluated every time they run; O-word lines move the point of
// execution. Errors of the language stop the run at their line, as in LinuxCNC.

#include "gcode/diagnostic_sink.h"
#include "gcode/expression.h"
#include "gcode/interpreter.h"
#include "gcode/lexer.h"
#include "gcode/ngc_line.h"
#include "hexamill/gcode/parser.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace hexamill::gcode::ngc {

/// One O-word line of a file, with the line it pairs with.
struct OLine
{
    std::uint32_t line = 0;
    std::uint64_t offset = 0;   ///< its first byte
    std::uint64_t next = 0;     ///< the first byte of the following line
    std::uint32_t compiled = 0; ///< index in SourceFile::lines
    /// sub -> endsub; if/elseif/else -> the next branch; while -> endwhile; endwhile -> while;
    /// do -> its closing while; closing while -> do; repeat -> endrepeat; endrepeat -> repeat;
    /// break/continue -> the loop's opening line. -1 none.
    std::int32_t match = -1;
    std::int32_t endIf = -1; ///< if/elseif/else: the endif
    bool closesDo = false;   ///< a `while` that closes a `do`
    bool called = false;     ///< sub: called before the flow reached its definition
    std::string problem;     ///< a structural error, reported when the line runs
};

/// A source file: the program or a subroutine file.
struct SourceFile
{
    std::string name;    ///< as shown in diagnostics
    std::string storage; ///< the text of a subroutine file (the program's is the caller's)
    std::string_view text;
    std::size_t begin = 0;   ///< after a BOM
    std::uint32_t index = 0; ///< in Program::files
    std::vector<OLine> os;
    std::unordered_map<std::uint32_t, std::uint32_t> oByLine;
    std::unordered_map<std::string, std::uint32_t> subs;             ///< label -> index in os
    std::unordered_map<std::uint32_t, std::uint32_t> compiledByLine; ///< other language lines
    std::vector<NgcLine> lines;
    /// Lines whose problem LinuxCNC finds even when the flow only skips over them (a sub
    /// defined inside another): index in os and the error, in line order. (Labels reused
    /// for several blocks are accepted: LinuxCNC's own remap-subroutines/qt_auto_probe_tool.ngc
    /// reuses one in an if's two branches; rs274 refuses some reuses, depending on which lines
    /// it has read, not all.)
    std::vector<std::pair<std::uint32_t, std::string>> duplicates;
    std::uint32_t seen = 0; ///< the furthest line the flow has read (or skipped over)
    /// A language line read once, by its number: the next pass through a loop runs it
    /// without the lexer. `next` is the offset of the following line, 0 when not cached.
    struct Cached
    {
        std::uint64_t next = 0;
        const char *start = nullptr;
        std::int32_t oIndex = -1; ///< an O-word line, else a compiled line
    };
    std::vector<Cached> cache;
    std::unique_ptr<Lexer> lexer;
};

class Runner final : public ParameterReader
{
public:
    Runner(std::string_view text, std::size_t begin, const ParseOptions &options, Program &program,
           DiagnosticSink &sink, const std::string &fileName);
    ~Runner() override;

    /// Runs the program to its end (M2/M30, the closing '%', the end of the text), an error
    /// of the language, or a cancel.
    void run();

    bool numbered(double index, std::uint32_t offset, double &value) override;
    bool named(std::uint32_t id, std::uint32_t offset, double &value) override;
    bool exists(std::uint32_t id) override;

private:
    struct Frame
    {
        std::uint32_t file = 0;         ///< the file of the subroutine
        std::int32_t sub = -1;          ///< its sub line (index in os), -1: the program
        std::uint32_t returnFile = 0;   ///< where the call was
        std::uint64_t returnOffset = 0; ///< the line after the call
        std::uint32_t returnLine = 0;   ///< its number
        std::uint32_t callLine = 0;     ///< the call's line
        std::array<double, 30> saved{}; ///< the caller's #1 ... #30
        std::vector<double> locals;     ///< named locals by name id
        std::vector<std::uint8_t> defined;
        std::vector<std::pair<std::uint32_t, double>> repeats; ///< repeat line, passes left
    };

    // ngc_runner.cpp: the loop, control flow, calls
    SourceFile &file() { return *m_files[m_current]; }
    bool step();
    void scan(SourceFile &f);
    void structure(SourceFile &f);
    void recordBlocks(const SourceFile &f);
    void control(SourceFile &f, std::uint32_t oIndex);
    void call(SourceFile &f, const OLine &o, const NgcLine &l);
    void leave(const OLine &o, const NgcLine &l);
    bool findSub(const std::string &label, std::uint32_t &fileIndex, std::uint32_t &oIndex,
                 const OLine &at);
    std::int32_t loadFile(const std::string &label);
    void seekTo(std::uint32_t fileIndex, std::uint64_t offset, std::uint32_t line);
    void jumpAfter(const OLine &o)
    {
        if (skipOver(o.line + 1) && readPast(o.line))
            seekTo(m_current, o.next, o.line + 1);
    }
    void jumpTo(const OLine &o)
    {
        if (skipOver(o.line) && readPast(o.line - 1))
            seekTo(m_current, o.offset, o.line);
    }
    /// LinuxCNC reads the lines of the same label on the way to the one it looks for
    /// (elseif, return, endsub): their expressions are evaluated, and an error in one is an
    /// error here. `last` is the last line read (inclusive).
    bool readPast(std::uint32_t last);
    /// A jump forward to `line` skips the lines between; false (and an error) when one of
    /// them reuses a label, which LinuxCNC finds as it reads past them.
    bool skipOver(std::uint32_t line);
    void switchRun();

    // ngc_execute.cpp: a compiled line as a block
    void executeLine(SourceFile &f, const char *lineStart, std::uint32_t line);
    bool finishStep(SourceFile &f, std::uint32_t line, const DiagnosticSink::Mark &mark);
    bool evaluate(const ExprRef &expr, std::uint32_t line, double &value);
    bool wordValue(const WordItem &w, std::uint32_t line, double &value);
    bool fillBlock(const NgcLine &l, Block &b);
    void comments(const NgcLine &l, std::uint32_t line);
    std::string substitute(const std::string &text);
    bool assign(const std::vector<Assignment> &assigns, std::uint32_t line);
    void fail(std::uint32_t line, std::uint32_t offset, std::string_view code, std::string message,
              bool nonAscii = false, const char *lineStart = nullptr);
    std::string where() const;

    // ngc_parameters.cpp: numbered and named parameters, and the interpreter's own
    bool systemRead(int index, double &value) const;
    bool systemWrite(int index, double value, std::uint32_t line, std::uint32_t offset);
    bool predefined(std::string_view name, double &value) const;
    Position programPosition() const;
    void syncProbe();

    const ParseOptions &m_options;
    Program &m_program;
    DiagnosticSink &m_sink;
    Interpreter m_interpreter;
    ExpressionPool m_pool;
    NameTable m_names;
    std::vector<std::unique_ptr<SourceFile>> m_files;
    std::vector<std::string> m_folders; ///< searched for subroutine files
    std::uint32_t m_current = 0;        ///< index in m_files
    std::vector<Frame> m_frames;
    std::array<double, 5602> m_numbered{};
    std::vector<double> m_globals;
    std::vector<std::uint8_t> m_globalDefined;
    double m_value = 0.0;
    double m_valueReturned = 0.0;
    std::uint64_t m_blocks = 0;
    std::uint32_t m_probesSeen = 0; ///< probes already copied into #5061 ... #5070
    bool m_stopped = false;
    bool m_readingPast = false; ///< readPast(): an undefined named parameter reads 0
    bool m_branchEntry = false; ///< the flow enters an elseif/else from a false condition
    std::uint32_t m_line = 0;   ///< the line running now
    std::unordered_set<std::uint64_t> m_reported; ///< (file, line) that reported already
    std::vector<double> m_stack;
    Block m_block;     ///< the line the lexer read
    Block m_lineBlock; ///< a compiled line's values
    std::vector<std::string> m_messageBuffer;
    // '%' delimiters of the program
    bool m_opened = false;
    bool m_closedByPercent = false;
    bool m_anyBlock = false;
    std::uint32_t m_openLine = 0;
    std::uint32_t m_endFile = 0;
};

} // namespace hexamill::gcode::ngc
