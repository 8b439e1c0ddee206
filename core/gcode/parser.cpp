#include "hexamill/gcode/parser.h"

#include "gcode/diagnostic_sink.h"
#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"
#include "gcode/lexer.h"
#include "gcode/ngc_runner.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hexamill::gcode {

namespace {

constexpr std::uint32_t kProgressLines = 65536;

/// UTF-16 by its byte order mark, or by the NUL bytes that ASCII text has in every other byte
/// when it is saved as UTF-16 without one.
bool isUtf16(std::string_view text, const char **which)
{
    if (text.size() >= 2) {
        const auto b0 = static_cast<unsigned char>(text[0]);
        const auto b1 = static_cast<unsigned char>(text[1]);
        if (b0 == 0xFF && b1 == 0xFE) {
            *which = "UTF-16 little-endian, with a byte order mark";
            return true;
        }
        if (b0 == 0xFE && b1 == 0xFF) {
            *which = "UTF-16 big-endian, with a byte order mark";
            return true;
        }
    }
    const std::size_t n = std::min<std::size_t>(text.size(), 512) & ~std::size_t(1);
    if (n < 4)
        return false;
    std::size_t zeroEven = 0, zeroOdd = 0;
    for (std::size_t i = 0; i < n; i += 2) {
        zeroEven += text[i] == '\0';
        zeroOdd += text[i + 1] == '\0';
    }
    const std::size_t pairs = n / 2;
    if (zeroOdd * 10 >= pairs * 9 && zeroEven == 0) {
        *which = "UTF-16 little-endian";
        return true;
    }
    if (zeroEven * 10 >= pairs * 9 && zeroOdd == 0) {
        *which = "UTF-16 big-endian";
        return true;
    }
    return false;
}

/// Line count for reserving the command vector (one memchr pass; CR-only files count CRs).
std::size_t estimateLines(std::string_view text)
{
    const auto count = [&](char c) {
        std::size_t lines = 0;
        const char *p = text.data();
        const char *end = p + text.size();
        while (p < end) {
            const void *hit = std::memchr(p, c, static_cast<std::size_t>(end - p));
            if (!hit)
                break;
            ++lines;
            p = static_cast<const char *>(hit) + 1;
        }
        return lines;
    };
    std::size_t lines = count('\n');
    if (lines == 0)
        lines = count('\r');
    return lines + 1;
}

/// Gives back a reserve that turned out more than a fifth too big (comment-heavy programs):
/// one copy at the end keeps the memory per motion block low.
template<typename Vector>
void shrinkIfWasteful(Vector &v)
{
    if (v.capacity() > 1024 && v.capacity() - v.size() > v.size() / 4) {
        Vector fitted;
        fitted.reserve(v.size());
        interp::adviseHugePages(fitted.data(), fitted.capacity() * sizeof(v[0]));
        fitted.assign(v.begin(), v.end());
        v.swap(fitted);
    }
}

/// How the program is delimited by '%' lines.
struct Delimiters
{
    bool opened = false;          ///< a '%' line before the first block
    bool closedByPercent = false; ///< a closing '%' line ended the program
    bool language = false;        ///< a line of the language: the language path must read it
    std::uint32_t openLine = 0;   ///< the opening '%' line
};

/// The one pass: lexes and executes line by line until the end of the text, the end of the
/// program, or a cancel from the progress callback (then program.cancelled is set).
Delimiters readLines(std::string_view text, const ParseOptions &options, Lexer &lexer,
                     Interpreter &interpreter, Program &program)
{
    Delimiters delimiters;
    Block block;
    bool anyBlock = false;
    std::uint32_t nextProgress = kProgressLines;
    while (lexer.next(block)) {
        if (block.kind == Block::Kind::Percent) {
            const char *percent = block.lineStart;
            while (*percent != '%')
                ++percent;
            const auto column = block.column(static_cast<std::uint32_t>(percent - block.lineStart));
            if (!delimiters.opened && !anyBlock) {
                delimiters.opened = true;
                delimiters.openLine = block.line;
            } else {
                interpreter.endByPercent(block.line, column, delimiters.opened);
                delimiters.closedByPercent = true;
            }
        } else if (block.kind == Block::Kind::Normal) {
            if (block.language) [[unlikely]] {
                delimiters.language = true;
                break;
            }
            anyBlock = anyBlock || block.words || block.gCount || block.mCount;
            interpreter.execute(block);
        }
        if (interpreter.ended())
            break;
        if (block.line >= nextProgress) {
            nextProgress += kProgressLines;
            if (options.progress
                && !options.progress(
                    static_cast<double>(lexer.position())
                    / static_cast<double>(std::max<std::size_t>(1, text.size())))) {
                program.cancelled = true;
                break;
            }
        }
    }
    return delimiters;
}

/// The warnings about the program's end: text after it, or an opening '%' never closed.
void reportEnd(const Delimiters &delimiters, Lexer &lexer, const Interpreter &interpreter,
               const Program &program, DiagnosticSink &sink)
{
    if (interpreter.ended()) {
        std::uint32_t column = 0;
        const std::uint32_t line = lexer.findContent(delimiters.closedByPercent, &column);
        if (line > 0) {
            const std::uint32_t how = program.commands.back().aux;
            const std::string end = delimiters.closedByPercent ? std::string("the closing %")
                                                               : cat("M", std::to_string(how));
            sink.warning(code::kAfterEnd, line, column,
                         cat("The program ended with ", end, " on line ",
                             std::to_string(interpreter.endLine()))
                             + "; everything after it is ignored.");
        }
    } else if (delimiters.opened) {
        sink.warning(code::kMissingPercent, delimiters.openLine, 1,
                     "The program starts with a '%' line but has no closing '%' line.");
    }
}

Program parseText(std::string_view text, const ParseOptions &options, const std::string &fileName)
{
    Program program;
    program.fileName = fileName;
    program.files.push_back(fileName);
    program.start = options.start;
    program.startToolOffset
        = options.baseToolOffset + Eigen::Vector3d(0.0, 0.0, options.modal.toolLengthMm);
    program.endModal = options.modal;
    program.endFeedMmPerMin = options.feedMmPerMin;
    program.byteCount = text.size();
    DiagnosticSink sink(program.diagnostics, fileName, options.maxDiagnostics);

    const char *encoding = nullptr;
    if (isUtf16(text, &encoding)) {
        sink.error(code::kEncoding, 1, 1,
                   std::string("The file is ") + encoding
                       + "; HexaMill reads G-code as ASCII or UTF-8. Save it as UTF-8 and open it "
                         "again.");
        sink.finish();
        return program;
    }
    std::size_t begin = 0;
    if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF
        && static_cast<unsigned char>(text[1]) == 0xBB
        && static_cast<unsigned char>(text[2]) == 0xBF)
        begin = 3; // UTF-8 byte order mark

    program.commands.reserve(estimateLines(text) + 16);
    interp::adviseHugePages(program.commands.data(), program.commands.capacity() * sizeof(Command));

    const LexerOptions lexerOptions{options.blockDelete, options.maxLineLength};
    Lexer lexer(text, begin, sink, lexerOptions);
    Interpreter interpreter(options, program, sink);
    const Delimiters delimiters = readLines(text, options, lexer, interpreter, program);
    if (delimiters.language) {
        // The program uses the language: the one pass stops at its first such line and the
        // language path reads the program again from the start.
        program.commands.clear();
        program.arcs.clear();
        program.splines.clear();
        program.texts.clear();
        program.frames.clear();
        program.modal.clear();
        program.diagnostics.clear();
        // Loops make commands no line count foresees: reserve room for 2^20 of them (72 MB of
        // address space; only the pages written take memory), so that a program of up to a
        // million moves is never copied while it grows.
        if (program.commands.capacity() < (std::size_t(1) << 20)) {
            std::vector<Command> room;
            room.reserve(std::size_t(1) << 20);
            interp::adviseHugePages(room.data(), room.capacity() * sizeof(Command));
            program.commands.swap(room);
        }
        DiagnosticSink languageSink(program.diagnostics, fileName, options.maxDiagnostics);
        ngc::Runner runner(text, begin, options, program, languageSink, fileName);
        runner.run();
        if (!program.cancelled && options.progress)
            options.progress(1.0);
        languageSink.finish();
        shrinkIfWasteful(program.commands);
        shrinkIfWasteful(program.arcs);
        return program;
    }
    interpreter.storeEndState();
    if (!program.cancelled) {
        reportEnd(delimiters, lexer, interpreter, program, sink);
        if (options.progress)
            options.progress(1.0);
    }
    program.lineCount = lexer.lineCount();
    sink.finish();
    shrinkIfWasteful(program.commands);
    shrinkIfWasteful(program.arcs);
    return program;
}

} // namespace

Program parseProgram(std::string_view text, const ParseOptions &options)
{
    return parseText(text, options, options.fileName);
}

Program parseFile(const std::string &path, const ParseOptions &options)
{
    const std::string &fileName = options.fileName.empty() ? path : options.fileName;
    const auto unreadable = [&](const std::string &why) {
        Program program;
        program.fileName = fileName;
        program.start = options.start;
        program.startToolOffset = options.baseToolOffset;
        Diagnostic d;
        d.file = fileName;
        d.severity = Severity::Error;
        d.code = std::string(code::kUnreadable);
        d.message = "The file cannot be read: " + why + ".";
        program.diagnostics.push_back(std::move(d));
        return program;
    };

    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return unreadable(std::strerror(errno));
    struct stat st
    {};
    if (::fstat(fd, &st) != 0) {
        const int error = errno;
        ::close(fd);
        return unreadable(std::strerror(error));
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(fd);
        return unreadable("it is a folder");
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return unreadable("it is not a regular file");
    }
    const auto size = static_cast<std::size_t>(st.st_size);
    if (size == 0) {
        ::close(fd);
        return parseText(std::string_view(), options, fileName);
    }
    void *data = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    const int mapError = errno;
    ::close(fd);
    if (data == MAP_FAILED)
        return unreadable(std::strerror(mapError));
    ::madvise(data, size, MADV_SEQUENTIAL);
    Program program
        = parseText(std::string_view(static_cast<const char *>(data), size), options, fileName);
    ::munmap(data, size);
    return program;
}

} // namespace hexamill::gcode
