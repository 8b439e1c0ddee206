// The language path's loop (ARCHITECTURE.md §4.2): reads line after line like the one-pass
// path, but the point of execution moves: O-word lines branch, loop, call and return. Every
// file's O-word lines are found and paired once (scan, structure); what is wrong with them is
// reported when the line runs, as LinuxCNC does, so a mistake in a subroutine that is never
// called does not refuse the program.

#include "gcode/ngc_runner.h"

#include "gcode/diagnostic_codes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace hexamill::gcode::ngc {

namespace {

constexpr std::uint64_t kProgressBlocks = 65536;

/// The folder of a path ("" for a bare file name).
std::string folderOf(const std::string &path)
{
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? std::string("/") : path.substr(0, slash);
}

bool isRegularFile(const std::string &path)
{
    struct stat st
    {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool isLoop(OKind k)
{
    return k == OKind::While || k == OKind::Do || k == OKind::Repeat;
}

/// The label as a message shows it: a label may hold any byte (LinuxCNC reads `o<…>` up to the
/// `>`), and a message is printable UTF-8.
std::string oName(const std::string &label)
{
    return cat("o", printableText(label, 80));
}

} // namespace

Runner::Runner(std::string_view text, std::size_t begin, const ParseOptions &options,
               Program &program, DiagnosticSink &sink, const std::string &fileName)
    : m_options(options)
    , m_program(program)
    , m_sink(sink)
    , m_interpreter(options, program, sink)
{
    auto main = std::make_unique<SourceFile>();
    main->name = fileName;
    main->text = text;
    main->begin = begin;
    main->index = 0;
    const LexerOptions lexerOptions{options.blockDelete, options.maxLineLength};
    main->lexer = std::make_unique<Lexer>(text, begin, sink, lexerOptions);
    m_files.push_back(std::move(main));
    if (m_program.files.empty())
        m_program.files.push_back(fileName);
    m_folders.push_back(folderOf(fileName));
    for (const std::string &folder : options.subroutinePath)
        if (!folder.empty())
            m_folders.push_back(folder);
    m_frames.emplace_back();
    m_numbered[5220] = 1.0;
    m_numbered[5599] = 1.0;
    scan(*m_files[0]);
}

Runner::~Runner() = default;

void Runner::scan(SourceFile &f)
{
    // Every line whose first word is an O-word, compiled now (its errors wait until it runs).
    const char *base = f.text.data();
    const char *p = base + f.begin;
    const char *end = base + f.text.size();
    std::uint32_t line = 0;
    while (p < end) {
        ++line;
        const char *e = p;
        while (e < end && *e != '\n' && *e != '\r')
            ++e;
        const char *next = e;
        if (next < end) {
            if (*next == '\r' && next + 1 < end && next[1] == '\n')
                next += 2;
            else
                ++next;
        }
        const std::string_view text(p, static_cast<std::size_t>(e - p));
        if (isOWordLine(text) && text.size() <= m_options.maxLineLength) {
            OLine o;
            o.line = line;
            o.offset = static_cast<std::uint64_t>(p - base);
            o.next = static_cast<std::uint64_t>(next - base);
            o.compiled = static_cast<std::uint32_t>(f.lines.size());
            NgcLine &l = f.lines.emplace_back();
            CompileError error;
            compileLine(text, m_pool, m_names, l, error);
            if (l.error) {
                l.errorOffset = error.offset;
                l.errorMessage = std::move(error.message);
            }
            f.oByLine.emplace(line, static_cast<std::uint32_t>(f.os.size()));
            f.os.push_back(std::move(o));
        }
        p = next;
    }
    if (f.index == 0)
        m_program.lineCount = line;
    structure(f);
    if (f.index == 0)
        recordBlocks(f);
}

void Runner::recordBlocks(const SourceFile &f)
{
    // The closed blocks of the program's own file, for Run from Line (Program::blocks).
    for (const OLine &o : f.os) {
        const NgcLine &l = f.lines[o.compiled];
        std::int32_t close = -1;
        OBlock::Kind kind = OBlock::Kind::If;
        switch (l.okind) {
        case OKind::Sub:
            kind = OBlock::Kind::Sub;
            close = o.match;
            break;
        case OKind::If:
            close = o.endIf;
            break;
        case OKind::While:
            kind = OBlock::Kind::Loop;
            close = o.closesDo ? -1 : o.match;
            break;
        case OKind::Do:
        case OKind::Repeat:
            kind = OBlock::Kind::Loop;
            close = o.match;
            break;
        default:
            break;
        }
        if (close >= 0)
            m_program.blocks.push_back(
                {kind, o.line, f.os[static_cast<std::size_t>(close)].line, oName(l.label)});
    }
}

void Runner::structure(SourceFile &f)
{
    // Pairs the O-words of one file by their labels and nesting; a mismatch becomes the
    // `problem` of the line where it shows.
    std::vector<std::uint32_t> open;
    std::vector<std::vector<std::uint32_t>> branches(f.os.size());
    const auto name = [&](std::uint32_t i) {
        const NgcLine &l = f.lines[f.os[i].compiled];
        return cat(oName(l.label), " ", std::string(oKindName(l.okind)));
    };
    for (std::uint32_t i = 0; i < f.os.size(); ++i) {
        OLine &o = f.os[i];
        const NgcLine &l = f.lines[o.compiled];
        if (l.error && l.okind == OKind::None)
            continue; // (a line with an error after its keyword still nests: rs274 sees it)
        if (!l.labelExpr.empty() && l.okind != OKind::Call) {
            o.problem = cat("o[...] ", std::string(oKindName(l.okind)),
                            ": a computed O-word number is read on call lines only.");
            continue;
        }
        const auto top = [&]() -> const NgcLine * {
            return open.empty() ? nullptr : &f.lines[f.os[open.back()].compiled];
        };
        const auto closes = [&](OKind opener) {
            const NgcLine *t = top();
            if (t && t->okind == opener && t->label == l.label)
                return true;
            if (t && t->okind == OKind::If && opener == OKind::If && t->label == l.label)
                return true;
            o.problem = t ? cat(name(i), " does not close ", name(open.back()), " (line ",
                                std::to_string(f.os[open.back()].line), ").")
                          : cat(name(i), " has no ", oName(l.label), " ",
                                std::string(oKindName(opener)), " before it.");
            return false;
        };
        switch (l.okind) {
        case OKind::Sub:
            for (std::uint32_t j : open)
                if (f.lines[f.os[j].compiled].okind == OKind::Sub) {
                    o.problem = cat(name(i),
                                    ": a subroutine cannot be defined inside another "
                                    "one (",
                                    name(j), ").");
                    f.duplicates.push_back({i, o.problem}); // found as the flow skips it too
                }
            if (f.subs.count(l.label))
                o.problem = cat(oName(l.label), " is defined twice (first on line ",
                                std::to_string(f.os[f.subs[l.label]].line), ").");
            else
                f.subs.emplace(l.label, i);
            open.push_back(i);
            break;
        case OKind::EndSub:
            if (closes(OKind::Sub)) {
                f.os[open.back()].match = static_cast<std::int32_t>(i);
                o.match = static_cast<std::int32_t>(open.back());
                open.pop_back();
            }
            break;
        case OKind::Return:
            // Returns from the subroutine it runs in, whatever its label (LinuxCNC's
            // retval.ngc writes "o1010 return" inside o1000 sub); outside one it fails when
            // it runs.
            break;
        case OKind::If:
        case OKind::Do:
        case OKind::Repeat:
            open.push_back(i);
            break;
        case OKind::While: {
            const NgcLine *t = top();
            if (t && t->okind == OKind::Do && t->label == l.label) {
                o.closesDo = true;
                o.match = static_cast<std::int32_t>(open.back());
                f.os[open.back()].match = static_cast<std::int32_t>(i);
                open.pop_back();
            } else {
                open.push_back(i);
            }
            break;
        }
        case OKind::ElseIf:
        case OKind::Else:
            if (closes(OKind::If)) {
                auto &chain = branches[open.back()];
                const std::uint32_t last = chain.empty() ? open.back() : chain.back();
                if (f.lines[f.os[last].compiled].okind == OKind::Else) {
                    o.problem = cat(name(i), " comes after ", oName(l.label), " else (line ",
                                    std::to_string(f.os[last].line), ").");
                    break;
                }
                f.os[last].match = static_cast<std::int32_t>(i);
                chain.push_back(i);
            }
            break;
        case OKind::EndIf:
            if (closes(OKind::If)) {
                const std::uint32_t opener = open.back();
                auto &chain = branches[opener];
                const std::uint32_t last = chain.empty() ? opener : chain.back();
                f.os[last].match = static_cast<std::int32_t>(i);
                f.os[opener].endIf = static_cast<std::int32_t>(i);
                for (std::uint32_t b : chain)
                    f.os[b].endIf = static_cast<std::int32_t>(i);
                open.pop_back();
            }
            break;
        case OKind::EndWhile:
        case OKind::EndRepeat:
            if (closes(l.okind == OKind::EndWhile ? OKind::While : OKind::Repeat)) {
                f.os[open.back()].match = static_cast<std::int32_t>(i);
                o.match = static_cast<std::int32_t>(open.back());
                open.pop_back();
            }
            break;
        case OKind::Break:
        case OKind::Continue: {
            std::int32_t loop = -1;
            for (auto j = open.rbegin(); j != open.rend() && loop < 0; ++j) {
                const NgcLine &s = f.lines[f.os[*j].compiled];
                if (s.label == l.label && (isLoop(s.okind) || s.okind == OKind::Sub))
                    loop = s.okind == OKind::Sub ? -2 : static_cast<std::int32_t>(*j);
            }
            if (loop >= 0
                && f.lines[f.os[static_cast<std::size_t>(loop)].compiled].okind == OKind::Repeat)
                o.problem = cat(name(i), ": break and continue work in while and do loops, "
                                         "not in repeat (LinuxCNC).");
            else if (loop < 0)
                o.problem = cat(name(i), " is not inside ", oName(l.label), " while or ",
                                oName(l.label), " do.");
            else
                o.match = loop;
            break;
        }
        default:
            break;
        }
    }
    for (std::uint32_t i : open) {
        const NgcLine &l = f.lines[f.os[i].compiled];
        const char *closer = l.okind == OKind::Sub     ? "endsub"
                             : l.okind == OKind::If    ? "endif"
                             : l.okind == OKind::While ? "endwhile"
                             : l.okind == OKind::Do    ? "while"
                                                       : "endrepeat";
        if (f.os[i].problem.empty())
            f.os[i].problem = cat(name(i), " is never closed: there is no ", oName(l.label), " ",
                                  closer, " after it in ", f.name, ".");
    }
}

void Runner::seekTo(std::uint32_t fileIndex, std::uint64_t offset, std::uint32_t line)
{
    if (fileIndex != m_current) {
        m_current = fileIndex;
        m_sink.setFile(m_files[fileIndex]->name);
    }
    m_files[fileIndex]->lexer->seek(static_cast<std::size_t>(offset), line);
}

void Runner::switchRun()
{
    SourceRun run;
    run.firstCommand = static_cast<std::uint32_t>(m_program.commands.size());
    run.file = m_files[m_current]->index;
    run.callLine = m_frames.size() > 1 ? m_frames[1].callLine : 0;
    auto &runs = m_program.runs;
    if (!runs.empty() && runs.back().file == run.file && runs.back().callLine == run.callLine)
        return;
    if (runs.empty() && run.file == 0 && run.callLine == 0)
        return;
    if (!runs.empty() && runs.back().firstCommand == run.firstCommand) {
        runs.back() = run;
        // Merging may leave two equal neighbours.
        if (runs.size() >= 2 && runs[runs.size() - 2].file == run.file
            && runs[runs.size() - 2].callLine == run.callLine)
            runs.pop_back();
        if (runs.size() == 1 && runs[0].file == 0 && runs[0].callLine == 0
            && runs[0].firstCommand == 0)
            runs.clear();
        return;
    }
    if (runs.empty())
        runs.push_back(SourceRun{});
    runs.push_back(run);
}

void Runner::run()
{
    m_sink.setFile(m_files[0]->name);
    while (!m_stopped && step()) {}
    m_interpreter.storeEndState();
    // The end of the text with a '%' opened and never closed.
    if (!m_stopped && !m_program.cancelled && !m_interpreter.ended() && m_opened)
        m_sink.warning(code::kMissingPercent, m_openLine, 1,
                       "The program starts with a '%' line but has no closing '%' line.");
    if (!m_stopped && !m_program.cancelled && m_interpreter.ended() && m_endFile == 0
        && m_frames.size() == 1) {
        // Text after the end, unless it is the program's subroutines.
        SourceFile &f = *m_files[0];
        bool subsAfter = false;
        for (const OLine &o : f.os)
            subsAfter
                = subsAfter
                  || (o.line > m_interpreter.endLine() && f.lines[o.compiled].okind == OKind::Sub);
        if (!subsAfter) {
            std::uint32_t column = 0;
            const std::uint32_t line = f.lexer->findContent(m_closedByPercent, &column);
            if (line > 0) {
                const std::uint32_t how = m_program.commands.back().aux;
                const std::string end = m_closedByPercent ? std::string("the closing %")
                                                          : cat("M", std::to_string(how));
                m_sink.setFile(f.name);
                m_sink.warning(code::kAfterEnd, line, column,
                               cat("The program ended with ", end, " on line ",
                                   std::to_string(m_interpreter.endLine()))
                                   + "; everything after it is ignored.");
            }
        }
    }
    m_sink.setFile(m_files[0]->name);
}

bool Runner::step()
{
    SourceFile &f = file();
    Block &b = m_block;
    const DiagnosticSink::Mark mark = m_sink.mark();
    // A language line that ran before (a loop's body): no lexing, no lookups.
    const std::uint32_t nextLine = f.lexer->lineCount() + 1;
    if (nextLine < f.cache.size() && f.cache[nextLine].next != 0) [[likely]] {
        const SourceFile::Cached c = f.cache[nextLine];
        m_line = nextLine;
        f.seen = std::max(f.seen, nextLine);
        if (++m_blocks > m_options.maxBlocks) {
            fail(nextLine, 0, code::kRunaway,
                 cat("More than ", std::to_string(m_options.maxBlocks),
                     " blocks were executed: a loop or a recursion that does not end? (The "
                     "limit is a setting.)"));
            return false;
        }
        f.lexer->seek(static_cast<std::size_t>(c.next), nextLine + 1);
        if (c.oIndex >= 0)
            control(f, static_cast<std::uint32_t>(c.oIndex));
        else
            executeLine(f, c.start, nextLine);
        return finishStep(f, nextLine, mark);
    }
    if (!f.lexer->next(b)) {
        if (m_frames.size() > 1)
            fail(m_line, 0, code::kOWord,
                 cat("The end of ", f.name, " came inside ",
                     oName(f.lines[f.os[static_cast<std::size_t>(m_frames.back().sub)].compiled]
                               .label),
                     " sub: its endsub is missing."));
        return false;
    }
    m_line = b.line;
    f.seen = std::max(f.seen, b.line);
    if (++m_blocks > m_options.maxBlocks) {
        fail(b.line, 0, code::kRunaway,
             cat("More than ", std::to_string(m_options.maxBlocks),
                 " blocks were executed: a loop or a recursion that does not end? (The limit "
                 "is a setting.)"));
        return false;
    }
    if (b.kind == Block::Kind::Percent) {
        if (m_current == 0 && m_frames.size() == 1) {
            const char *percent = b.lineStart;
            while (*percent != '%')
                ++percent;
            const auto column = b.column(static_cast<std::uint32_t>(percent - b.lineStart));
            if (!m_opened && !m_anyBlock) {
                m_opened = true;
                m_openLine = b.line;
            } else {
                m_interpreter.endByPercent(b.line, column, m_opened);
                m_closedByPercent = true;
            }
        }
    } else if (b.kind == Block::Kind::Normal) {
        if (b.language) {
            m_sink.rollback(mark); // the compiler reads the whole line again
            m_anyBlock = true;
            const auto o = f.oByLine.find(b.line);
            if (f.cache.size() <= b.line)
                f.cache.resize(std::max<std::size_t>(b.line + 1, f.cache.size() * 2));
            f.cache[b.line] = {f.lexer->position(), b.lineStart,
                               o != f.oByLine.end() ? static_cast<std::int32_t>(o->second) : -1};
            if (o != f.oByLine.end())
                control(f, o->second);
            else
                executeLine(f, b.lineStart, b.line);
        } else {
            m_anyBlock = m_anyBlock || b.words || b.gCount || b.mCount;
            m_interpreter.execute(b);
        }
    }
    return finishStep(f, b.line, mark);
}

bool Runner::finishStep(SourceFile &f, std::uint32_t line, const DiagnosticSink::Mark &mark)
{
    // A line in a loop reports its warnings and errors once, not on every pass.
    if (!m_stopped && m_sink.mark().size > mark.size) {
        const std::uint64_t key = (static_cast<std::uint64_t>(f.index) << 32) | line;
        if (!m_reported.insert(key).second)
            m_sink.rollback(mark);
    }
    syncProbe();
    if (m_interpreter.ended()) {
        m_endFile = m_current;
        return false;
    }
    if (m_blocks % kProgressBlocks == 0 && m_options.progress) {
        const SourceFile &main = *m_files[0];
        const double fraction = static_cast<double>(main.lexer->position())
                                / static_cast<double>(std::max<std::size_t>(1, main.text.size()));
        if (!m_options.progress(std::min(fraction, 0.99))) {
            m_program.cancelled = true;
            return false;
        }
    }
    return true;
}

void Runner::control(SourceFile &f, std::uint32_t oIndex)
{
    OLine &o = f.os[oIndex];
    const NgcLine &l = f.lines[o.compiled];
    if (l.error) {
        fail(o.line, l.errorOffset, compileErrorCode(l), l.errorMessage, l.nonAscii);
        return;
    }
    if (!o.problem.empty()) {
        fail(o.line, l.oOffset, code::kOWord, o.problem, l.nonAscii);
        return;
    }
    const bool entry = m_branchEntry;
    m_branchEntry = false;
    double v = 0.0;
    switch (l.okind) {
    case OKind::Sub:
        if (o.called && m_current == 0 && m_frames.size() == 1) {
            fail(o.line, l.oOffset, code::kOWord,
                 cat(oName(l.label),
                     " sub is defined after the line that called it, inside the program's flow; "
                     "define subroutines before the program or after its M2 (LinuxCNC refuses "
                     "this too)."));
            return;
        }
        if (o.match < 0)
            return;
        jumpAfter(f.os[static_cast<std::size_t>(o.match)]);
        return;
    case OKind::EndSub:
    case OKind::Return:
        leave(o, l);
        return;
    case OKind::Call:
        call(f, o, l);
        return;
    case OKind::If:
    case OKind::ElseIf:
        // An elseif's condition is evaluated even after the branch before it ran: LinuxCNC
        // reads it, and an error in it is an error (measured).
        if (!evaluate(l.condition, o.line, v))
            return;
        if (l.okind == OKind::ElseIf && !entry) { // the branch before ran: past the endif
            jumpAfter(f.os[static_cast<std::size_t>(o.endIf)]);
            return;
        }
        if (v == 0.0) {
            m_branchEntry = true;
            jumpTo(f.os[static_cast<std::size_t>(o.match)]);
        }
        return;
    case OKind::Else:
        if (!entry)
            jumpAfter(f.os[static_cast<std::size_t>(o.endIf)]);
        return;
    case OKind::EndIf:
    case OKind::Do:
        return;
    case OKind::While:
        if (!evaluate(l.condition, o.line, v))
            return;
        if (o.closesDo) {
            if (v != 0.0)
                jumpAfter(f.os[static_cast<std::size_t>(o.match)]);
        } else if (v == 0.0) {
            jumpAfter(f.os[static_cast<std::size_t>(o.match)]);
        }
        return;
    case OKind::EndWhile:
        jumpTo(f.os[static_cast<std::size_t>(o.match)]);
        return;
    case OKind::Repeat: {
        if (!evaluate(l.condition, o.line, v))
            return;
        const double passes = std::nearbyint(v); // LinuxCNC rounds half to even
        if (passes <= 0.0) {
            jumpAfter(f.os[static_cast<std::size_t>(o.match)]);
            return;
        }
        m_frames.back().repeats.emplace_back(oIndex, passes);
        return;
    }
    case OKind::EndRepeat: {
        auto &repeats = m_frames.back().repeats;
        const auto opener = static_cast<std::uint32_t>(o.match);
        while (!repeats.empty() && repeats.back().first != opener)
            repeats.pop_back();
        if (repeats.empty())
            return;
        if (--repeats.back().second > 0.0) {
            jumpAfter(f.os[opener]);
        } else {
            repeats.pop_back();
        }
        return;
    }
    case OKind::Break:
    case OKind::Continue: {
        const OLine &loop = f.os[static_cast<std::size_t>(o.match)];
        const NgcLine &ll = f.lines[loop.compiled];
        const OLine &closer = f.os[static_cast<std::size_t>(loop.match)];
        if (l.okind == OKind::Break)
            jumpAfter(closer);
        else if (ll.okind == OKind::Do)
            jumpTo(closer); // re-tests the while
        else
            jumpTo(loop);
        return;
    }
    case OKind::None:
        return;
    }
}

bool Runner::findSub(const std::string &label, std::uint32_t &fileIndex, std::uint32_t &oIndex,
                     const OLine &at)
{
    (void) at;
    const auto look = [&](std::uint32_t i) {
        const auto it = m_files[i]->subs.find(label);
        if (it == m_files[i]->subs.end())
            return false;
        fileIndex = i;
        oIndex = it->second;
        return true;
    };
    if (look(m_current) || look(0))
        return true;
    for (std::uint32_t i = 1; i < m_files.size(); ++i)
        if (look(i))
            return true;
    if (label.size() < 3 || label.front() != '<')
        return false;
    const std::int32_t loaded = loadFile(label);
    return loaded >= 0 && look(static_cast<std::uint32_t>(loaded));
}

std::int32_t Runner::loadFile(const std::string &label)
{
    const std::string name = label.substr(1, label.size() - 2);
    if (name.find('/') != std::string::npos || name == "." || name == "..")
        return -1;
    for (const std::string &folder : m_folders) {
        const std::string path = folder + "/" + name + ".ngc";
        for (std::uint32_t i = 1; i < m_files.size(); ++i)
            if (m_files[i]->name == path)
                return -1; // loaded already, and it does not define the label
        if (!isRegularFile(path))
            continue;
        std::ifstream in(path, std::ios::binary);
        if (!in)
            continue;
        std::ostringstream ss;
        ss << in.rdbuf();
        auto f = std::make_unique<SourceFile>();
        f->name = path;
        f->storage = ss.str();
        f->text = f->storage;
        if (f->text.size() >= 3 && static_cast<unsigned char>(f->text[0]) == 0xEF
            && static_cast<unsigned char>(f->text[1]) == 0xBB
            && static_cast<unsigned char>(f->text[2]) == 0xBF)
            f->begin = 3;
        f->index = static_cast<std::uint32_t>(m_program.files.size());
        m_program.files.push_back(path);
        const LexerOptions lexerOptions{m_options.blockDelete, m_options.maxLineLength};
        f->lexer = std::make_unique<Lexer>(f->text, f->begin, m_sink, lexerOptions);
        const auto index = static_cast<std::int32_t>(m_files.size());
        m_files.push_back(std::move(f));
        scan(*m_files.back());
        return index;
    }
    return -1;
}

bool Runner::readPast(std::uint32_t last)
{
    SourceFile &f = file();
    const auto here = f.oByLine.find(m_line);
    if (here == f.oByLine.end() || last <= m_line)
        return true;
    const std::string &label = f.lines[f.os[here->second].compiled].label;
    const std::uint32_t from = m_line;
    for (std::uint32_t j = here->second + 1; j < f.os.size() && f.os[j].line <= last; ++j) {
        const NgcLine &l = f.lines[f.os[j].compiled];
        if (l.error || l.label != label || l.condition.empty()
            || !(l.okind == OKind::ElseIf || l.okind == OKind::Return || l.okind == OKind::EndSub))
            continue;
        // (rs274 then refuses LN[-1] but not a named parameter undefined here.)
        double ignored = 0.0;
        m_line = f.os[j].line;
        m_readingPast = true;
        const bool ok = evaluate(l.condition, m_line, ignored);
        m_readingPast = false;
        m_line = from;
        if (!ok)
            return false;
    }
    return true;
}

bool Runner::skipOver(std::uint32_t line)
{
    // LinuxCNC jumps straight to a line it has read before, and reads the way to one it has
    // not; only then does it see a reused label on the way.
    SourceFile &f = file();
    const std::uint32_t from = std::max(m_line, f.seen);
    f.seen = std::max(f.seen, line);
    for (const auto &[j, problem] : f.duplicates) {
        const OLine &d = f.os[j];
        if (d.line > from && d.line < line) {
            fail(d.line, f.lines[d.compiled].oOffset, code::kOWord, problem,
                 f.lines[d.compiled].nonAscii);
            return false;
        }
    }
    return true;
}

void Runner::call(SourceFile &f, const OLine &o, const NgcLine &l)
{
    std::string label = l.label;
    if (!l.labelExpr.empty()) {
        double number = 0.0;
        if (!evaluate(l.labelExpr, o.line, number))
            return;
        const double whole = std::nearbyint(number);
        if (!(whole >= 0 && whole < 1e9) || std::fabs(number - whole) > 1e-4) {
            fail(o.line, l.oOffset, code::kOWord,
                 cat("o[...] call: the O-word number ", debugNumber(number),
                     " is not a whole number from 0 to 999999999."),
                 l.nonAscii);
            return;
        }
        label = std::to_string(static_cast<long long>(whole));
    }
    double args[30];
    for (std::size_t i = 0; i < l.args.size(); ++i)
        if (!evaluate(l.args[i], o.line, args[i]))
            return;
    if (m_frames.size() > m_options.maxCallDepth) {
        fail(o.line, l.oOffset, code::kCallDepth,
             cat("Calls are nested more than ", std::to_string(m_options.maxCallDepth),
                 " deep here: a subroutine that calls itself without end? (LinuxCNC allows 9 "
                 "levels.)"),
             l.nonAscii);
        return;
    }
    std::uint32_t fileIndex = 0, oIndex = 0;
    if (!findSub(label, fileIndex, oIndex, o)) {
        std::string folders;
        for (const std::string &d : m_folders)
            folders += (folders.empty() ? "" : ", ") + d;
        const bool named = label.front() == '<';
        fail(o.line, l.oOffset, code::kOWord,
             named ? cat("There is no subroutine ", oName(label), " in this program, and no file ",
                         printableText(label.substr(1, label.size() - 2), 80), ".ngc in ", folders,
                         ".")
                   : cat("There is no subroutine ", oName(label), " in this program."),
             l.nonAscii);
        return;
    }
    SourceFile &target = *m_files[fileIndex];
    OLine &sub = target.os[oIndex];
    if (!sub.problem.empty() || sub.match < 0) {
        const NgcLine &sl = target.lines[sub.compiled];
        const std::string problem
            = sub.problem.empty() ? cat(oName(sl.label), " sub has no endsub.") : sub.problem;
        fail(o.line, l.oOffset, code::kOWord, cat("Cannot call ", oName(label), ": ", problem),
             l.nonAscii);
        return;
    }
    if (fileIndex == m_current && sub.line > o.line)
        sub.called = true;
    Frame frame;
    frame.file = fileIndex;
    frame.sub = static_cast<std::int32_t>(oIndex);
    frame.returnFile = m_current;
    frame.returnOffset = o.next;
    frame.returnLine = o.line + 1;
    frame.callLine = o.line;
    for (std::size_t i = 0; i < 30; ++i)
        frame.saved[i] = m_numbered[i + 1];
    // The arguments are #1 ... #n; the rest of #1 ... #30 read 0 inside (measured with rs274;
    // the manual's wording suggests they keep the caller's values, they do not).
    for (std::size_t i = 0; i < 30; ++i)
        m_numbered[i + 1] = i < l.args.size() ? args[i] : 0.0;
    (void) f; // #<_value> keeps the last return's value inside the call (as in rs274)
    m_frames.push_back(std::move(frame));
    m_interpreter.enterCallLevel(); // M70 ... M73 save per call level
    seekTo(fileIndex, sub.next, sub.line + 1);
    switchRun();
}

void Runner::leave(const OLine &o, const NgcLine &l)
{
    if (m_frames.size() == 1) {
        fail(o.line, l.oOffset, code::kOWord,
             cat(oName(l.label), " ", std::string(oKindName(l.okind)),
                 " outside a subroutine call."),
             l.nonAscii);
        return;
    }
    // endsub [v] and return [v] set #<_value> (v may read the last #<_value>); without a
    // value both read 0 afterwards.
    double v = 0.0;
    if (!l.condition.empty() && !evaluate(l.condition, o.line, v))
        return;
    m_value = v;
    m_valueReturned = l.condition.empty() ? 0.0 : 1.0;
    const Frame frame = std::move(m_frames.back());
    m_frames.pop_back();
    m_interpreter.leaveCallLevel(o.line, l.oOffset + 1); // restores what M73 saved there
    for (std::size_t i = 0; i < 30; ++i)
        m_numbered[i + 1] = frame.saved[i];
    seekTo(frame.returnFile, frame.returnOffset, frame.returnLine);
    switchRun();
}

std::string Runner::where() const
{
    // The call chain, innermost first: "in o<b> called from prog.ngc:12, o<a> called from 3".
    std::string s;
    for (std::size_t i = m_frames.size(); i-- > 1;) {
        const Frame &fr = m_frames[i];
        const SourceFile &sf = *m_files[fr.file];
        const NgcLine &sl = sf.lines[sf.os[static_cast<std::size_t>(fr.sub)].compiled];
        s += cat(s.empty() ? " (in " : ", in ", oName(sl.label), " called from ",
                 m_files[fr.returnFile]->name, ":", std::to_string(fr.callLine));
    }
    if (!s.empty())
        s += ")";
    return s;
}

void Runner::fail(std::uint32_t line, std::uint32_t offset, std::string_view code,
                  std::string message, bool nonAscii, const char *lineStart)
{
    std::uint32_t column = offset + 1;
    if (nonAscii && lineStart) {
        Block b;
        b.reset(lineStart, line);
        b.nonAscii = true;
        column = b.column(offset);
    }
    m_sink.error(code, line, column, message + where());
    m_stopped = true;
}

} // namespace hexamill::gcode::ngc
