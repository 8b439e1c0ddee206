// What is not a word: bad numbers, stray characters, control bytes, invalid UTF-8, and the
// constructs HexaMill knows but does not support (U V W, polar coordinates), and the hand-over
// of language lines to the language path.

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
    if (*q == '@' || *q == '^')
        return language(b, q); // polar coordinates: rare, the language path reads them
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

const char *Lexer::language(Block &b, const char *q)
{
    // The rest of the line is the language path's (ngc_line.cpp reads the whole line again).
    (void) q;
    b.content = true;
    b.language = true;
    return skipLine(q);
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
