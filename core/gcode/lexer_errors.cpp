// What is not a word: bad numbers, stray characters, control bytes, invalid UTF-8, and the
// constructs HexaMill knows but does not support (parameters, expressions, O-words, U V W).

#include "gcode/lexer.h"
#include "gcode/lexer_internal.h"

#include <cstdio>
#include <string>

namespace hexamill::gcode {

using namespace lex;

namespace {

std::string printable(char c)
{
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f)
        return std::string("'") + c + "'";
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%02X", u);
    return buf;
}

/// "nan", "inf" or "infinity" (any case) at `q`, followed by something that is not a letter:
/// its length, else 0. Numbers like these are not G-code, but they are what a broken
/// post-processor writes, and a machinist should read that, not four errors about N, A, N.
std::size_t notANumberWord(const char *q, const char *end)
{
    for (const std::string_view word : {"infinity", "nan", "inf"}) {
        if (static_cast<std::size_t>(end - q) < word.size())
            continue;
        bool same = true;
        for (std::size_t i = 0; i < word.size() && same; ++i)
            same = (q[i] | 0x20) == word[i];
        const char *after = q + word.size();
        if (same && (after == end || classOf(*after) != CharClass::Letter))
            return word.size();
    }
    return 0;
}

std::string controlName(unsigned char c)
{
    static const char *const names[32]
        = {"NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL", "BS",  "TAB", "LF",
           "VT",  "FF",  "CR",  "SO",  "SI",  "DLE", "DC1", "DC2", "DC3", "DC4", "NAK",
           "SYN", "ETB", "CAN", "EM",  "SUB", "ESC", "FS",  "GS",  "RS",  "US"};
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%02X (%s)", c, c < 32 ? names[c] : "DEL");
    return buf;
}

/// The kind of O-word at q ("o100 sub": subroutines, "o101 while": loops, ...); marks in `b`
/// whether it opens or closes a block of lines.
std::string oWordKind(Block &b, const char *q, const char *eol)
{
    const char *s = q + 1;
    while (s < eol && (isDigit(*s) || isBlank(*s)))
        ++s;
    if (s < eol && *s == '<') {
        while (s < eol && *s != '>')
            ++s;
        if (s < eol)
            ++s;
    }
    while (s < eol && isBlank(*s))
        ++s;
    std::string keyword;
    while (s < eol && classOf(*s) == CharClass::Letter)
        keyword += static_cast<char>(*s++ | 0x20);
    if (keyword == "sub" || keyword == "if" || keyword == "while" || keyword == "do"
        || keyword == "repeat")
        b.nesting = 1;
    else if (keyword == "endsub" || keyword == "endif" || keyword == "endwhile"
             || keyword == "endrepeat")
        b.nesting = -1;
    if (keyword == "sub" || keyword == "endsub" || keyword == "call" || keyword == "return")
        return "O-word subroutines";
    if (keyword == "if" || keyword == "elseif" || keyword == "else" || keyword == "endif")
        return "O-word conditionals";
    if (keyword == "while" || keyword == "endwhile" || keyword == "do" || keyword == "repeat"
        || keyword == "endrepeat" || keyword == "break" || keyword == "continue")
        return "O-word loops";
    return "O-words";
}

} // namespace

const char *Lexer::numberError(Block &b, char letter, const ScannedNumber &n, std::uint32_t offset)
{
    const std::uint32_t column = b.column(offset);
    if (letter != 'G' && letter != 'M')
        b.unknown |= Block::bit(letter);
    std::string what(1, letter);
    switch (n.status) {
    case NumberStatus::Missing: {
        const char *word = skipNumberBlanks(n.end, m_end);
        if (const std::size_t length = notANumberWord(word, m_end)) {
            m_sink.error(code::kBadNumber, b.line, column,
                         cat(what, " needs a number after it; '", std::string_view(word, length),
                             "' is not a number."));
            b.error = true;
            return word + length;
        }
        m_sink.error(code::kBadNumber, b.line, column, what + " needs a number after it.");
        break;
    }
    case NumberStatus::TwoPoints:
        m_sink.error(code::kBadNumber, b.line, column,
                     "The number after " + what + " has two decimal points.");
        break;
    case NumberStatus::Exponent:
        m_sink.error(code::kBadNumber, b.line, column,
                     "The number after " + what
                         + " uses exponent notation (e.g. 1.5e-3), which G-code does not "
                           "have; write the number out in full.");
        break;
    case NumberStatus::DecimalComma:
        m_sink.error(code::kBadNumber, b.line, column,
                     "The number after " + what
                         + " has a decimal comma; G-code numbers use a decimal point.");
        break;
    case NumberStatus::TooManyDigits:
        m_sink.error(code::kNumberRange, b.line, column,
                     cat("The number after ", what, " has ", std::to_string(n.digits))
                         + " digits; at most " + std::to_string(kMaxNumberDigits)
                         + " are allowed.");
        break;
    case NumberStatus::Ok:
        break;
    }
    b.error = true;
    return n.end;
}

const char *Lexer::unsupportedAxis(Block &b, const char *start, const char *q, std::uint32_t offset)
{
    const ScannedNumber n = scanNumber(q, m_end, false);
    const char *e = n.end > q ? n.end : q;
    if (!(b.unsupportedKinds & Block::kOnceUvwAxes)) {
        b.unsupportedKinds |= Block::kOnceUvwAxes;
        m_sink.error(
            code::kUnsupported, b.line, b.column(offset),
            cat("unsupported: U, V and W axes (",
                printableText(std::string_view(start, static_cast<std::size_t>(e - start)), 40),
                ")"));
    }
    b.error = true;
    return e;
}

const char *Lexer::lexOther(Block &b, const char *q)
{
    b.content = true;
    b.error = true;
    const char c = *q;
    const std::uint32_t column = col(b, q);
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
        const int len = utf8SequenceLength(q, m_end);
        if (len == 0)
            return invalidUtf8(b, q, false);
        b.nonAscii = true;
        if (len == 3 && u == 0xEF && static_cast<unsigned char>(q[1]) == 0xBB
            && static_cast<unsigned char>(q[2]) == 0xBF) {
            m_sink.error(code::kEncoding, b.line, column,
                         "A byte order mark (U+FEFF) is only allowed at the very start of the "
                         "file.");
            return q + len;
        }
        m_sink.error(code::kUnknownWord, b.line, col(b, q),
                     cat("'", std::string_view(q, static_cast<std::size_t>(len)))
                         + "' is not G-code; letters other than A-Z are only allowed in "
                           "comments.");
        return q + len;
    }
    if (isDigit(c) || c == '.' || c == '+' || c == '-') {
        const ScannedNumber n = scanNumber(q, m_end, false);
        const char *e = n.end > q ? n.end : q + 1;
        m_sink.error(code::kBadNumber, b.line, column,
                     cat("The number '",
                         printableText(std::string_view(q, static_cast<std::size_t>(e - q)), 40))
                         + "' has no letter in front of it.");
        return e;
    }
    switch (c) {
    case '@':
    case '^': {
        const ScannedNumber n = scanNumber(q + 1, m_end, false);
        const char *e = n.end > q + 1 ? n.end : q + 1;
        if (!(b.unsupportedKinds & Block::kOncePolar)) {
            b.unsupportedKinds |= Block::kOncePolar;
            m_sink.error(
                code::kUnsupported, b.line, column,
                cat("unsupported: polar coordinates (",
                    printableText(std::string_view(q, static_cast<std::size_t>(e - q)), 40), ")"));
        }
        return e;
    }
    case ')':
        m_sink.error(code::kUnknownWord, b.line, column, "')' without a '(' that opens a comment.");
        break;
    case '/':
        m_sink.error(code::kUnknownWord, b.line, column,
                     "'/' (block delete) is only allowed at the start of a line.");
        break;
    case '%':
        m_sink.error(code::kUnknownWord, b.line, column,
                     "'%' (program delimiter) is only allowed alone on its own line.");
        break;
    default:
        m_sink.error(code::kUnknownWord, b.line, column,
                     printable(c) + " is not allowed in G-code outside comments.");
        break;
    }
    return q + 1;
}

const char *Lexer::unsupported(Block &b, const char *q, std::string_view what)
{
    b.content = true;
    b.error = true;
    const std::uint8_t kindBit = what == "parameters"    ? Block::kOnceParameters
                                 : what == "expressions" ? Block::kOnceExpressions
                                                         : Block::kOnceOWords;
    if (b.unsupportedKinds & kindBit)
        return skipLine(q);
    b.unsupportedKinds |= kindBit;
    // The construct as written, so the machinist sees what was meant ("o100 sub").
    const char *e = q;
    const char *eol = skipLine(q);
    if (*q == '[') {
        int depth = 0;
        for (; e < eol; ++e) {
            if (*e == '[')
                ++depth;
            else if (*e == ']' && --depth == 0) {
                ++e;
                break;
            }
        }
    } else {
        while (e < eol && *e != ';' && (*e != '(' || e == q))
            ++e;
    }
    while (e > q && isBlank(e[-1]))
        --e;
    const std::string quoted
        = printableText(std::string_view(q, static_cast<std::size_t>(e - q)), 40);
    std::string kind(what);
    if (what == "O-word")
        kind = oWordKind(b, q, eol);
    m_sink.error(code::kUnsupported, b.line, col(b, q),
                 "unsupported: " + kind + " (" + quoted + ")");
    return eol;
}

const char *Lexer::skipValue(const char *q) const
{
    const char *eol = skipLine(q);
    if (q >= eol)
        return q;
    if (*q == '[') {
        int depth = 0;
        for (; q < eol; ++q) {
            if (*q == '[')
                ++depth;
            else if (*q == ']' && --depth == 0)
                return q + 1;
        }
        return q;
    }
    if (*q == '#') {
        q = skipNumberBlanks(q + 1, eol);
        if (q < eol && (*q == '#' || *q == '['))
            return skipValue(q);
        if (q < eol && *q == '<') {
            while (q < eol && *q != '>')
                ++q;
            return q < eol ? q + 1 : q;
        }
        while (q < eol && (isDigit(*q) || isNumberBlank(*q)))
            ++q;
        return q;
    }
    return q + 1;
}

const char *Lexer::unsupportedValue(Block &b, char letter, const char *q)
{
    b.error = true;
    const char *e = skipValue(q);
    const bool parameter = *q == '#';
    const std::uint8_t kind = parameter ? Block::kOnceParameters : Block::kOnceExpressions;
    if (!(b.unsupportedKinds & kind)) {
        b.unsupportedKinds |= kind;
        const char *shown = e;
        while (shown > q && isBlank(shown[-1]))
            --shown;
        m_sink.error(
            code::kUnsupported, b.line, col(b, q),
            std::string("unsupported: ") + (parameter ? "parameters" : "expressions") + " ("
                + letter
                + printableText(std::string_view(q, static_cast<std::size_t>(shown - q)), 40)
                + ")");
    }
    return e;
}

const char *Lexer::binary(Block &b, const char *q)
{
    const auto u = static_cast<unsigned char>(*q);
    const auto byte = static_cast<std::size_t>(q - m_text);
    m_sink.error(code::kBinary, b.line, col(b, q),
                 cat("Control character ", controlName(u), " at byte offset ", std::to_string(byte))
                     + " of the file: this is not a text G-code file (binary or corrupted). The "
                       "line was skipped.");
    b.content = true;
    b.error = true;
    b.words = 0;
    b.gCount = b.mCount = b.messageCount = 0;
    return skipLine(q + 1);
}

const char *Lexer::invalidUtf8(Block &b, const char *q, bool inComment)
{
    const auto u = static_cast<unsigned char>(*q);
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", u);
    const std::string message = std::string("Byte ") + hex + " at byte offset "
                                + std::to_string(static_cast<std::size_t>(q - m_text))
                                + " is not valid UTF-8 (the file may use another encoding, "
                                  "e.g. Latin-1); save it as UTF-8.";
    if (inComment) {
        m_sink.warning(code::kEncoding, b.line, col(b, q), message);
    } else {
        m_sink.error(code::kEncoding, b.line, col(b, q), message);
        b.error = true;
    }
    // Later columns count this byte as one character.
    b.nonAscii = true;
    return q + 1;
}

} // namespace hexamill::gcode
