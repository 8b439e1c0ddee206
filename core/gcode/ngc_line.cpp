// The compiler of RS274/NGC language lines (ARCHITECTURE.md §4.2). Like LinuxCNC it first
// removes the blanks and folds the letters to lower case outside comments ("# < Z Safe >" is
// "#<zsafe>", "G 1" is "g1"), keeping for every remaining character its byte offset in the real
// line, so that errors still point at the right column.

#include "gcode/ngc_line.h"

#include "gcode/diagnostic_codes.h"
#include "gcode/diagnostic_sink.h"

#include <cmath>

namespace hexamill::gcode::ngc {

namespace {

bool isBlankChar(char c)
{
    return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r';
}

struct Squeezed
{
    std::string text;
    std::vector<std::uint32_t> origin;
};

Squeezed squeeze(std::string_view line)
{
    Squeezed s;
    s.text.reserve(line.size());
    s.origin.reserve(line.size());
    bool comment = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (comment) {
            s.text.push_back(c);
            s.origin.push_back(static_cast<std::uint32_t>(i));
            comment = c != ')';
            continue;
        }
        if (isBlankChar(c))
            continue;
        if (c == ';')
            break;
        if (c == '(')
            comment = true;
        s.text.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c | 0x20) : c);
        s.origin.push_back(static_cast<std::uint32_t>(i));
    }
    return s;
}

struct Keyword
{
    std::string_view text;
    OKind kind;
};
constexpr Keyword kKeywords[] = {
    {"sub", OKind::Sub},
    {"endsub", OKind::EndSub},
    {"call", OKind::Call},
    {"return", OKind::Return},
    {"if", OKind::If},
    {"elseif", OKind::ElseIf},
    {"else", OKind::Else},
    {"endif", OKind::EndIf},
    {"while", OKind::While},
    {"endwhile", OKind::EndWhile},
    {"do", OKind::Do},
    {"repeat", OKind::Repeat},
    {"endrepeat", OKind::EndRepeat},
    {"break", OKind::Break},
    {"continue", OKind::Continue},
};

class LineCompiler
{
public:
    LineCompiler(const Squeezed &s, ExpressionPool &pool, NameTable &names, NgcLine &out,
                 CompileError &error)
        : m_s(s)
        , m_text(s.text)
        , m_pool(pool)
        , m_expr(pool, names, s.text, s.origin)
        , m_out(out)
        , m_error(error)
    {}

    void run()
    {
        std::size_t pos = 0;
        if (pos < m_text.size() && m_text[pos] == '/')
            ++pos;
        // A line number first.
        if (pos < m_text.size() && m_text[pos] == 'n') {
            std::size_t e = pos + 1;
            while (e < m_text.size()
                   && ((m_text[e] >= '0' && m_text[e] <= '9') || m_text[e] == '.'))
                ++e;
            if (e > pos + 1)
                pos = e;
        }
        if (pos < m_text.size() && m_text[pos] == 'o') {
            oWord(pos);
            return;
        }
        items(pos);
    }

private:
    std::uint32_t originOf(std::size_t pos) const
    {
        if (m_s.origin.empty())
            return 0;
        return pos < m_s.origin.size() ? m_s.origin[pos] : m_s.origin.back() + 1;
    }
    void fail(std::size_t pos, std::string message)
    {
        if (m_out.error)
            return;
        m_out.error = true;
        m_error.offset = originOf(pos);
        m_error.message = std::move(message);
    }
    void failExpr()
    {
        if (m_out.error)
            return;
        m_out.error = true;
        m_error.offset = m_expr.errorOffset();
        m_error.message = m_expr.error();
    }

    void oWord(std::size_t pos)
    {
        m_out.oOffset = originOf(pos);
        const std::size_t start = pos;
        ++pos;
        if (pos < m_text.size() && m_text[pos] >= '0' && m_text[pos] <= '9') {
            std::size_t e = pos;
            double label = 0.0;
            while (e < m_text.size() && m_text[e] >= '0' && m_text[e] <= '9') {
                label = label * 10 + (m_text[e] - '0');
                ++e;
            }
            if (e - pos > 9)
                return fail(start, "O-word numbers have at most 9 digits.");
            m_out.label = std::to_string(static_cast<long long>(label));
            pos = e;
        } else if (pos < m_text.size() && m_text[pos] == '<') {
            const std::size_t close = m_text.find('>', pos);
            if (close == std::string::npos)
                return fail(start, "The O-word name is not closed with '>'.");
            if (close == pos + 1)
                return fail(start, "The O-word name between '<' and '>' is empty.");
            m_out.label = m_text.substr(pos, close - pos + 1);
            pos = close + 1;
        } else if (pos < m_text.size() && m_text[pos] == '[') {
            // o[#1 + 100]: the number is the value of the expression when the line runs.
            if (!m_expr.bracketed(pos, m_out.labelExpr))
                return failExpr();
            m_out.label = "[]";
        } else {
            return fail(start, "An O-word needs a number or a <name> after the O (o100, "
                               "o<name>).");
        }
        std::size_t e = pos;
        while (e < m_text.size() && m_text[e] >= 'a' && m_text[e] <= 'z')
            ++e;
        const std::string_view word = std::string_view(m_text).substr(pos, e - pos);
        for (const Keyword &k : kKeywords)
            if (k.text == word)
                m_out.okind = k.kind;
        if (m_out.okind == OKind::None)
            return fail(pos, word.empty()
                                 ? cat("O", printableText(m_out.label, 80),
                                       " needs a keyword after it (sub, call, "
                                       "if, while, ...).")
                                 : cat("'", printableText(word, 40),
                                       "' is not an O-word keyword (sub endsub call return if "
                                       "elseif else endif while endwhile do repeat endrepeat "
                                       "break continue)."));
        pos = e;
        switch (m_out.okind) {
        case OKind::If:
        case OKind::ElseIf:
        case OKind::While:
        case OKind::Repeat:
            if (pos >= m_text.size() || m_text[pos] != '[')
                return fail(pos, cat("O", printableText(m_out.label, 80), " ", std::string(word),
                                     " needs its condition in brackets, e.g. [#1 LT 10]."));
            if (!m_expr.bracketed(pos, m_out.condition))
                return failExpr();
            break;
        case OKind::Return:
        case OKind::EndSub:
            if (pos < m_text.size() && m_text[pos] == '['
                && !m_expr.bracketed(pos, m_out.condition))
                return failExpr();
            break;
        case OKind::Call:
            while (pos < m_text.size() && m_text[pos] == '[') {
                ExprRef arg;
                if (!m_expr.bracketed(pos, arg))
                    return failExpr();
                if (m_out.args.size() >= 30)
                    return fail(pos, "A call takes at most 30 arguments (#1 ... #30).");
                m_out.args.push_back(arg);
            }
            break;
        default:
            break;
        }
        // Only comments may follow.
        while (pos < m_text.size()) {
            if (m_text[pos] == '(') {
                if (!skipComment(pos))
                    return;
                continue;
            }
            return fail(pos,
                        cat("Nothing but a comment may follow O", printableText(m_out.label, 80),
                            " ", std::string(word), " on its line."));
        }
    }

    /// The comment at `pos` (its '('): records it and moves past its ')'; false (and the
    /// line's error) when it is not closed.
    bool skipComment(std::size_t &pos)
    {
        const std::size_t close = m_text.find(')', pos);
        if (close == std::string::npos) {
            fail(pos, "The comment that starts here is not closed with ')' on this line.");
            return false;
        }
        comment(pos, close);
        pos = close + 1;
        return true;
    }

    void comment(std::size_t open, std::size_t close)
    {
        std::string_view body = std::string_view(m_text).substr(open + 1, close - open - 1);
        std::size_t i = 0;
        while (i < body.size() && isBlankChar(body[i]))
            ++i;
        body.remove_prefix(i);
        struct Prefix
        {
            std::string_view text;
            CommentItem::Kind kind;
        };
        static constexpr Prefix kPrefixes[] = {{"msg,", CommentItem::Kind::Msg},
                                               {"debug,", CommentItem::Kind::Debug},
                                               {"print,", CommentItem::Kind::Print},
                                               {"abort,", CommentItem::Kind::Abort}};
        for (const Prefix &p : kPrefixes) {
            if (body.size() < p.text.size())
                continue;
            bool same = true;
            for (std::size_t k = 0; k < p.text.size() && same; ++k)
                same = (body[k] | 0x20) == p.text[k] || (body[k] == ',' && p.text[k] == ',');
            if (!same)
                continue;
            CommentItem c;
            c.kind = p.kind;
            c.offset = originOf(open);
            std::string_view text = body.substr(p.text.size());
            while (!text.empty() && isBlankChar(text.front()))
                text.remove_prefix(1);
            while (!text.empty() && isBlankChar(text.back()))
                text.remove_suffix(1);
            c.text = std::string(text);
            m_out.comments.push_back(std::move(c));
            return;
        }
    }

    void items(std::size_t pos)
    {
        std::uint32_t seen = 0;
        while (pos < m_text.size() && !m_out.error) {
            const char c = m_text[pos];
            if (c == '(') {
                if (!skipComment(pos))
                    return;
                continue;
            }
            if (c == '#') {
                Assignment a;
                if (!m_expr.parameterTarget(pos, a.target))
                    return failExpr();
                if (pos >= m_text.size() || m_text[pos] != '=')
                    return fail(pos, "A parameter at the start of a word is an assignment and "
                                     "needs '=' and a value (#1 = 5).");
                ++pos;
                if (!m_expr.realValue(pos, a.value))
                    return failExpr();
                m_out.assigns.push_back(a);
                continue;
            }
            if (c >= 'a' && c <= 'z') {
                const char letter = static_cast<char>(c - 'a' + 'A');
                const std::size_t at = pos;
                if (letter == 'O')
                    return fail(at, "An O-word must be the first word of its line.");
                if (letter == 'U' || letter == 'V' || letter == 'W')
                    return fail(at,
                                cat("unsupported: U, V and W axes (", std::string(1, letter), ")"));
                ++pos;
                WordItem w;
                w.letter = letter;
                w.offset = originOf(at);
                if (!m_expr.realValue(pos, w.expr))
                    return failExpr();
                const Instruction &first = m_pool.code[w.expr.first];
                if (w.expr.count == 1 && first.op == Op::Constant) {
                    w.value = first.value;
                    m_pool.code.resize(w.expr.first);
                    w.expr = {};
                } else {
                    w.constant = false;
                }
                if (letter != 'G' && letter != 'M') {
                    const std::uint32_t bit = 1u << (letter - 'A');
                    if (seen & bit)
                        return fail(at,
                                    cat(std::string(1, letter), " appears twice on this line."));
                    seen |= bit;
                }
                m_out.words.push_back(w);
                continue;
            }
            if (c == '@' || c == '^') {
                // Polar coordinates: a word like any other (bits 26 and 27 of `seen`).
                const std::size_t at = pos++;
                WordItem w;
                w.letter = c;
                w.offset = originOf(at);
                if (!m_expr.realValue(pos, w.expr))
                    return failExpr();
                const Instruction &first = m_pool.code[w.expr.first];
                if (w.expr.count == 1 && first.op == Op::Constant) {
                    w.value = first.value;
                    m_pool.code.resize(w.expr.first);
                    w.expr = {};
                } else {
                    w.constant = false;
                }
                const std::uint32_t bit = c == '@' ? 1u << 26 : 1u << 27;
                if (seen & bit)
                    return fail(at, cat(std::string(1, c), " appears twice on this line."));
                seen |= bit;
                m_out.words.push_back(w);
                continue;
            }
            if (c == ']')
                return fail(pos, "']' without a '[' that opens an expression.");
            if (c == ')')
                return fail(pos, "')' without a '(' that opens a comment.");
            return fail(pos, cat("'", printableText(std::string_view(m_text).substr(pos, 1)),
                                 "' is not allowed here; a word starts with a letter."));
        }
    }

    const Squeezed &m_s;
    const std::string &m_text;
    ExpressionPool &m_pool;
    ExpressionCompiler m_expr;
    NgcLine &m_out;
    CompileError &m_error;
};

} // namespace

std::string_view oKindName(OKind kind)
{
    for (const Keyword &k : kKeywords)
        if (k.kind == kind)
            return k.text;
    return "";
}

void compileLine(std::string_view line, ExpressionPool &pool, NameTable &names, NgcLine &out,
                 CompileError &error)
{
    for (const char c : line)
        if (static_cast<unsigned char>(c) >= 0x80)
            out.nonAscii = true;
    const Squeezed s = squeeze(line);
    LineCompiler compiler(s, pool, names, out, error);
    compiler.run();
}

std::string_view compileErrorCode(const NgcLine &line)
{
    if (!line.errorCode.empty())
        return line.errorCode;
    return line.errorMessage.rfind("unsupported: ", 0) == 0 ? code::kUnsupported
                                                            : code::kExpression;
}

bool isOWordLine(std::string_view line)
{
    std::size_t i = 0;
    const auto blanks = [&] {
        while (i < line.size() && isBlankChar(line[i]))
            ++i;
    };
    blanks();
    if (i < line.size() && line[i] == '/') {
        ++i;
        blanks();
    }
    if (i < line.size() && (line[i] == 'n' || line[i] == 'N')) {
        ++i;
        while (i < line.size()
               && ((line[i] >= '0' && line[i] <= '9') || line[i] == '.' || isBlankChar(line[i])))
            ++i;
    }
    return i < line.size() && (line[i] == 'o' || line[i] == 'O');
}

} // namespace hexamill::gcode::ngc
