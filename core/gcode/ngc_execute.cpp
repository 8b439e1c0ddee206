// A compiled language line run as one block (ARCHITECTURE.md §4.2): every value on the line
// is read first, then the parameters are written, then the block runs in the Interpreter like
// any other (LinuxCNC's order: all reads on a line happen before any write).

#include "gcode/diagnostic_codes.h"
#include "gcode/ngc_runner.h"

#include <cmath>

namespace hexamill::gcode::ngc {

namespace {

/// Letters whose value LinuxCNC reads as a whole number (within 1e-4).
bool isIntegerWord(char letter)
{
    return letter == 'T' || letter == 'H' || letter == 'D' || letter == 'L' || letter == 'N';
}

std::string codeName(char letter, double v)
{
    return cat(std::string(1, letter), formatNumber(v, 6));
}

} // namespace

bool Runner::evaluate(const ExprRef &expr, std::uint32_t line, double &value)
{
    EvalError error;
    if (m_pool.evaluate(expr, *this, value, error, m_stack))
        return true;
    // A parameter that cannot be read reported itself (with its own code) already.
    if (!error.message.empty())
        fail(line, error.offset, code::kEvaluation, error.message);
    return false;
}

bool Runner::wordValue(const WordItem &w, std::uint32_t line, double &value)
{
    if (w.constant) {
        value = w.value;
        return true;
    }
    return evaluate(w.expr, line, value);
}

bool Runner::fillBlock(const NgcLine &l, Block &b)
{
    for (const WordItem &w : l.words) {
        double v = 0.0;
        if (!wordValue(w, b.line, v))
            return false;
        if (w.letter == '@' || w.letter == '^') {
            const std::size_t k = w.letter == '@' ? 0 : 1;
            b.polar = static_cast<std::uint8_t>(b.polar | (1u << k));
            b.polarValue[k] = v;
            b.polarOffset[k] = w.offset;
        } else if (w.letter == 'G' || w.letter == 'M') {
            const double tenths = v * 10.0;
            const double rounded = std::nearbyint(tenths);
            const bool whole = std::abs(v - std::nearbyint(v)) <= 1e-4;
            if (v < 0.0 || rounded > 65535.0
                || (w.letter == 'G' ? std::abs(tenths - rounded) > 1e-3 : !whole)) {
                fail(b.line, w.offset, code::kUnknownCode,
                     cat(codeName(w.letter, v), " is not ",
                         w.letter == 'G' ? "a G-code." : "an M-code (M numbers are whole)."));
                return false;
            }
            const auto t
                = static_cast<std::uint16_t>(w.letter == 'G' ? rounded : std::nearbyint(v) * 10);
            std::uint8_t &count = w.letter == 'G' ? b.gCount : b.mCount;
            if (count >= Block::kMaxCodes) {
                fail(b.line, w.offset, code::kModalConflict,
                     cat("More than ", std::to_string(Block::kMaxCodes), " ",
                         std::string(1, w.letter), " codes on one line."));
                return false;
            }
            if (w.letter == 'G') {
                b.g[count] = t;
                b.gOffset[count] = w.offset;
            } else {
                b.m[count] = t;
                b.mOffset[count] = w.offset;
            }
            ++count;
        } else {
            if (isIntegerWord(w.letter) && std::abs(v - std::nearbyint(v)) <= 1e-4)
                v = std::nearbyint(v);
            const auto i = static_cast<std::size_t>(w.letter - 'A');
            b.words |= Block::bit(w.letter);
            b.value[i] = v;
            b.offset[i] = w.offset;
        }
        b.content = true;
    }
    return true;
}

std::string Runner::substitute(const std::string &text)
{
    // (DEBUG, ...) and (PRINT, ...): #n and #<name> are replaced by their values ("%f").
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '#') {
            out.push_back(text[i]);
            continue;
        }
        std::size_t j = i + 1;
        while (j < text.size() && (text[j] == ' ' || text[j] == '\t'))
            ++j;
        if (j < text.size() && text[j] == '<') {
            const std::size_t close = text.find('>', j);
            if (close != std::string::npos) {
                std::string name;
                for (std::size_t k = j + 1; k < close; ++k)
                    if (text[k] != ' ' && text[k] != '\t')
                        name.push_back(static_cast<char>(
                            text[k] >= 'A' && text[k] <= 'Z' ? text[k] | 0x20 : text[k]));
                const std::uint32_t id = m_names.intern(name);
                double v = 0.0;
                const bool ok = exists(id) && named(id, 0, v);
                out += ok ? debugNumber(v) : std::string("######");
                i = close;
                continue;
            }
        } else if (j < text.size() && text[j] >= '0' && text[j] <= '9') {
            std::size_t k = j;
            int index = 0;
            while (k < text.size() && text[k] >= '0' && text[k] <= '9' && index < 100000)
                index = index * 10 + (text[k++] - '0');
            double v = 0.0;
            if (index >= 1 && index <= 5601 && systemRead(index, v))
                out += debugNumber(v);
            else if (index >= 1 && index <= 5601)
                out += debugNumber(m_numbered[static_cast<std::size_t>(index)]);
            else
                out += "######";
            i = k - 1;
            continue;
        }
        out.push_back('#');
    }
    return out;
}

void Runner::comments(const NgcLine &l, std::uint32_t line)
{
    for (const CommentItem &c : l.comments) {
        if (c.kind == CommentItem::Kind::Abort) {
            fail(line, c.offset, code::kAbort,
                 cat("The program aborts here: ", printableText(substitute(c.text))));
            return;
        }
        if (c.kind == CommentItem::Kind::Debug && m_numbered[5599] == 0.0)
            continue; // #5599 = 0 turns (DEBUG, ...) off, as in LinuxCNC
        Command &cmd = m_interpreter.emit(CommandKind::Message, line, c.offset + 1);
        cmd.aux = static_cast<std::uint32_t>(m_program.texts.size());
        cmd.flags = c.kind == CommentItem::Kind::Debug   ? kDebugMessage
                    : c.kind == CommentItem::Kind::Print ? kPrintOnly
                                                         : 0;
        m_program.texts.push_back(c.kind == CommentItem::Kind::Msg ? c.text : substitute(c.text));
    }
}

bool Runner::assign(const std::vector<Assignment> &assigns, std::uint32_t line)
{
    // Reads first: every value and every computed parameter number.
    struct Write
    {
        const Assignment *a;
        double index;
        double value;
    };
    Write writes[32];
    std::vector<Write> more;
    std::size_t n = 0;
    for (const Assignment &a : assigns) {
        Write w{&a, a.target.index, 0.0};
        if (a.target.dynamic) {
            if (!evaluate(a.target.indexExpr, line, w.index))
                return false;
        }
        if (!evaluate(a.value, line, w.value))
            return false;
        if (n < 32)
            writes[n++] = w;
        else
            more.push_back(w);
    }
    const auto write = [&](const Write &w) {
        const Assignment &a = *w.a;
        if (a.target.named) {
            const std::string &name = m_names.name(a.target.id);
            double ignored = 0.0;
            if (predefined(name, ignored)) {
                fail(line, a.target.offset, code::kParameter,
                     cat("#<", printableText(name, 80),
                         "> is read-only: it is one of LinuxCNC's predefined "
                         "parameters."));
                return false;
            }
            const std::uint32_t id = a.target.id;
            const bool global = NameTable::isGlobal(name);
            std::vector<double> &values = global ? m_globals : m_frames.back().locals;
            std::vector<std::uint8_t> &defined = global ? m_globalDefined : m_frames.back().defined;
            if (values.size() <= id) {
                values.resize(id + 1, 0.0);
                defined.resize(id + 1, 0);
            }
            values[id] = w.value;
            defined[id] = 1;
            return true;
        }
        const double rounded = std::nearbyint(w.index);
        if (std::abs(w.index - rounded) > 1e-4) {
            fail(line, a.target.offset, code::kParameter,
                 cat("#", formatNumber(w.index, 6), ": parameter numbers are whole numbers."));
            return false;
        }
        if (rounded < 1 || rounded > 5601) {
            fail(line, a.target.offset, code::kParameter,
                 cat("#", formatNumber(w.index, 6),
                     " is out of range: numbered parameters are #1 ... #5601."));
            return false;
        }
        const int index = static_cast<int>(rounded);
        if (!systemWrite(index, w.value, line, a.target.offset))
            return false;
        m_numbered[static_cast<std::size_t>(index)] = w.value;
        return true;
    };
    for (std::size_t i = 0; i < n; ++i)
        if (!write(writes[i]))
            return false;
    for (const Write &w : more)
        if (!write(w))
            return false;
    return true;
}

void Runner::executeLine(SourceFile &f, const char *lineStart, std::uint32_t line)
{
    std::uint32_t index = 0;
    const auto it = f.compiledByLine.find(line);
    if (it != f.compiledByLine.end()) {
        index = it->second;
    } else {
        const char *start = lineStart;
        const char *end = f.text.data() + f.text.size();
        const char *e = start;
        while (e < end && *e != '\n' && *e != '\r')
            ++e;
        index = static_cast<std::uint32_t>(f.lines.size());
        NgcLine &l = f.lines.emplace_back();
        const std::string_view text(start, static_cast<std::size_t>(e - start));
        if (text.size() > m_options.maxLineLength) {
            l.error = true;
            l.errorOffset = static_cast<std::uint32_t>(m_options.maxLineLength);
            l.errorCode = code::kLineTooLong;
            l.errorMessage
                = cat("Line is ", std::to_string(text.size()), " characters long; at most ",
                      std::to_string(m_options.maxLineLength), " are allowed.");
        } else {
            CompileError error;
            compileLine(text, m_pool, m_names, l, error);
            if (l.error) {
                l.errorOffset = error.offset;
                l.errorMessage = std::move(error.message);
            }
        }
        f.compiledByLine.emplace(line, index);
    }
    const NgcLine &l = f.lines[index];
    if (l.error) {
        fail(line, l.errorOffset, compileErrorCode(l), l.errorMessage, l.nonAscii, lineStart);
        return;
    }
    Block &b = m_lineBlock;
    b.reset(lineStart, line);
    b.nonAscii = l.nonAscii;
    b.content = !l.words.empty() || !l.comments.empty() || !l.assigns.empty();
    if (!fillBlock(l, b))
        return;
    // A named parameter assigned on this line exists from here on (LinuxCNC creates it when it
    // reads the assignment), so that `#<n> = [#<n> + 1]` starts from 0.
    for (const Assignment &a : l.assigns) {
        if (!a.target.named)
            continue;
        const std::string &name = m_names.name(a.target.id);
        const bool global = NameTable::isGlobal(name);
        std::vector<double> &values = global ? m_globals : m_frames.back().locals;
        std::vector<std::uint8_t> &defined = global ? m_globalDefined : m_frames.back().defined;
        if (values.size() <= a.target.id) {
            values.resize(a.target.id + 1, 0.0);
            defined.resize(a.target.id + 1, 0);
        }
        defined[a.target.id] = 1;
    }
    if (!l.assigns.empty() && !assign(l.assigns, line))
        return;
    comments(l, line);
    if (m_stopped)
        return;
    m_interpreter.execute(b);
}

} // namespace hexamill::gcode::ngc
