// The line loop and the words: the one-pass tokenizer's hot path. Numbers are read by
// lexer_internal.h / lexer_number.cpp, comments in lexer_comments.cpp, everything that is not
// a plain word in lexer_errors.cpp.

#include "gcode/lexer.h"

#include "gcode/lexer_internal.h"

#include <string>

namespace hexamill::gcode {

using namespace lex;

int utf8SequenceLength(const char *p, const char *end)
{
    const auto b0 = static_cast<unsigned char>(p[0]);
    if (b0 < 0x80)
        return 1;
    int len = 0;
    unsigned char lo = 0x80, hi = 0xBF; // allowed range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        len = 2;
    } else if (b0 == 0xE0) {
        len = 3;
        lo = 0xA0;
    } else if ((b0 >= 0xE1 && b0 <= 0xEC) || b0 == 0xEE || b0 == 0xEF) {
        len = 3;
    } else if (b0 == 0xED) {
        len = 3;
        hi = 0x9F;
    } else if (b0 == 0xF0) {
        len = 4;
        lo = 0x90;
    } else if (b0 >= 0xF1 && b0 <= 0xF3) {
        len = 4;
    } else if (b0 == 0xF4) {
        len = 4;
        hi = 0x8F;
    } else {
        return 0;
    }
    if (end - p < len)
        return 0;
    const auto b1 = static_cast<unsigned char>(p[1]);
    if (b1 < lo || b1 > hi)
        return 0;
    for (int i = 2; i < len; ++i) {
        const auto b = static_cast<unsigned char>(p[i]);
        if (b < 0x80 || b > 0xBF)
            return 0;
    }
    return len;
}

std::uint32_t Block::column(std::uint32_t byteOffset) const
{
    if (!nonAscii)
        return byteOffset + 1;
    std::uint32_t n = 0;
    for (std::uint32_t i = 0; i < byteOffset; ++i)
        if ((static_cast<unsigned char>(lineStart[i]) & 0xC0) != 0x80)
            ++n;
    return n + 1;
}

Lexer::Lexer(std::string_view text, std::size_t begin, DiagnosticSink &sink,
             const LexerOptions &options)
    : m_text(text.data())
    , m_p(text.data() + begin)
    , m_end(text.data() + text.size())
    , m_sink(sink)
    , m_options(options)
{
    // The last character of the text that is not a digit: a digit run that starts before it
    // must end at it, so the lexer can read such runs without checking for the end.
    m_digitStop = m_end;
    while (m_digitStop > m_p && isDigit(m_digitStop[-1]))
        --m_digitStop;
    m_digitStop = m_digitStop > m_p ? m_digitStop - 1 : m_p;
}

const char *Lexer::quickWord(Block &b, const char *q)
{
    // The usual word, "X-12.3456" or "G1": a letter directly followed by digits with at most
    // one point, then a letter, a blank before a letter, a comment or the line end. Anything
    // else (blanks inside, O/U/V/W, parameters, odd numbers, repeated words, errors) is left
    // to lexWord, which reads every word; this only keeps the common case short.
    constexpr std::uint32_t kSlowLetters
        = Block::bit('O') | Block::bit('U') | Block::bit('V') | Block::bit('W');
    const char letter = upper(*q);
    const std::uint32_t bit = Block::bit(letter);
    const char *r = q + 1;
    if ((bit & kSlowLetters) || r >= m_end)
        return nullptr;
    const bool negative = *r == '-';
    r += (*r == '-' || *r == '+');
    std::uint64_t mantissa = 0;
    const char *digitsStart = r;
    r = r < m_digitStop ? readDigitsUnchecked(r, mantissa) : readDigits(r, m_end, mantissa);
    int digits = static_cast<int>(r - digitsStart);
    int fraction = 0;
    if (r < m_end && *r == '.') {
        const char *f = ++r;
        r = r < m_digitStop ? readDigitsUnchecked(r, mantissa) : readDigits(r, m_end, mantissa);
        fraction = static_cast<int>(r - f);
        digits += fraction;
    }
    if (digits == 0 || digits > 19 || fraction > 22 || mantissa > kMaxExactMantissa)
        return nullptr;
    const bool isCode = letter == 'G' || letter == 'M';
    const char *next = r; // where the line loop goes on: after the blanks that follow
    if (r < m_end) {
        const char c = *r;
        if (c == '.' || c == ',' || ((c == 'e' || c == 'E') && !isCode))
            return nullptr;
        if (isNumberBlank(c)) {
            next = skipNumberBlanks(r, m_end);
            if (next < m_end && (isDigit(*next) || *next == '.'))
                return nullptr; // "X1 0" is X10
        }
    }
    const auto offset = static_cast<std::uint32_t>(q - b.lineStart);
    if (isCode) {
        int tenths = -1;
        if (!negative) {
            if (fraction == 0 && mantissa <= 6553u)
                tenths = static_cast<int>(mantissa * 10u);
            else if (fraction == 1)
                tenths = static_cast<int>(mantissa);
        }
        std::uint8_t &count = letter == 'G' ? b.gCount : b.mCount;
        if (tenths < 0 || count >= Block::kMaxCodes)
            return nullptr;
        if (letter == 'G') {
            b.g[count] = static_cast<std::uint16_t>(tenths);
            b.gOffset[count] = offset;
        } else {
            b.m[count] = static_cast<std::uint16_t>(tenths);
            b.mOffset[count] = offset;
        }
        ++count;
    } else {
        if (b.words & bit)
            return nullptr;
        const double m = static_cast<double>(mantissa);
        // Clinger's fast path: both operands exact, so one correctly rounded division.
        const double v = fraction == 0 ? m : m / kPow10[fraction];
        const auto index = static_cast<std::size_t>(letter - 'A');
        b.words |= bit;
        b.value[index] = negative ? -v : v;
        b.offset[index] = offset;
    }
    b.content = true;
    return next;
}

bool Lexer::next(Block &b)
{
    if (m_p >= m_end)
        return false;
    const char *q = m_p;
    b.reset(q, ++m_line);
    m_lineMark = m_sink.mark();
    const char *limit = static_cast<std::size_t>(m_end - q) > m_options.maxLineLength
                            ? q + m_options.maxLineLength
                            : m_end;
    bool tooLongReported = false;

    while (q < m_end && isBlank(*q))
        ++q;
    if (q < m_end) {
        if (*q == '/') {
            if (m_options.blockDelete) {
                b.kind = Block::Kind::Deleted;
                q = skipLine(q);
            } else {
                ++q;
            }
        } else if (*q == '%') {
            b.kind = Block::Kind::Percent;
            b.content = true;
            q = skipLine(q);
        }
    }

    while (q < m_end) {
        if (q >= limit && !isLineEnd(*q) && !tooLongReported) {
            tooLong(b, q);
            tooLongReported = true;
            q = skipLine(q);
            continue;
        }
        switch (classOf(*q)) {
        case CharClass::Blank:
            ++q;
            continue;
        case CharClass::Letter:
            if (const char *r = quickWord(b, q)) {
                q = r;
                continue;
            }
            q = lexWord(b, q);
            continue;
        case CharClass::LineFeed:
        case CharClass::Return:
            break;
        case CharClass::OpenParen:
            q = lexComment(b, q);
            continue;
        case CharClass::Semicolon:
            q = lexLineComment(b, q);
            continue;
        case CharClass::Hash:
        case CharClass::OpenBracket:
            q = language(b, q);
            continue;
        case CharClass::Control:
            q = binary(b, q);
            continue;
        default:
            q = lexOther(b, q);
            continue;
        }
        break; // at the line end
    }
    if (!tooLongReported && static_cast<std::size_t>(q - b.lineStart) > m_options.maxLineLength)
        tooLong(b, q);
    m_p = endLine(q);
    return true;
}

void Lexer::tooLong(Block &b, const char *q)
{
    const char *eol = skipLine(q);
    const auto length = static_cast<std::size_t>(eol - b.lineStart);
    m_sink.rollback(m_lineMark); // what was found before the limit: not worth reading
    m_sink.error(code::kLineTooLong, b.line,
                 b.column(static_cast<std::uint32_t>(std::min(length, m_options.maxLineLength))),
                 cat("Line is ", std::to_string(length), " characters long; at most ")
                     + std::to_string(m_options.maxLineLength)
                     + " are allowed. The line was skipped.");
    b.error = true;
    b.words = 0;
    b.gCount = b.mCount = b.messageCount = 0;
}

const char *Lexer::lexWord(Block &b, const char *q)
{
    const char letter = upper(*q);
    const auto offset = static_cast<std::uint32_t>(q - b.lineStart);
    const char *start = q;
    ++q;
    b.content = true;

    if (letter == 'O')
        return language(b, start);

    const char *peek = q < m_end && isNumberBlank(*q) ? skipNumberBlanks(q, m_end) : q;
    if (peek < m_end && (*peek == '#' || *peek == '[' || *peek == '-' || *peek == '+')) {
        // "X#1", "X[2*3]", "X-#1", "X-[1]": a value of the language.
        const char *r = peek;
        if (*r == '-' || *r == '+')
            r = skipNumberBlanks(r + 1, m_end);
        if (r < m_end && (*r == '#' || *r == '['))
            return language(b, start);
    }
    if (peek < m_end && classOf(*peek) == CharClass::Letter && letter != 'G' && letter != 'M') {
        // "X sin[30]": a function as the value.
        const char *r = peek;
        while (r < m_end && classOf(*r) == CharClass::Letter)
            ++r;
        r = skipNumberBlanks(r, m_end);
        if (r < m_end && *r == '[' && r - peek >= 2)
            return language(b, start);
    }
    if (letter == 'U' || letter == 'V' || letter == 'W')
        return unsupportedAxis(b, start, q, offset);

    const bool isCode = letter == 'G' || letter == 'M';

    const ScannedNumber n = scanNumberInline(q, m_end, isCode);
    if (n.status != NumberStatus::Ok) [[unlikely]]
        return numberError(b, letter, n, offset);

    if (isCode)
        return storeCode(b, letter, n, offset);

    const std::uint32_t bit = Block::bit(letter);
    if (b.words & bit) [[unlikely]] {
        m_sink.error(code::kRepeatedWord, b.line, b.column(offset),
                     std::string(1, letter) + " appears twice on this line.");
        b.error = true;
        return n.end;
    }
    const auto index = static_cast<std::size_t>(letter - 'A');
    b.words |= bit;
    b.value[index] = n.value;
    b.offset[index] = offset;
    return n.end;
}

const char *Lexer::storeCode(Block &b, char letter, const ScannedNumber &n, std::uint32_t offset)
{
    const int tenths = codeTenths(n);
    if (tenths < 0) {
        const std::uint32_t column = b.column(offset);
        if (letter == 'G') {
            m_sink.error(code::kUnknownCode, b.line, column,
                         cat("G", formatNumber(n.value, 6), " is not a G-code."));
            b.error = true;
        } else {
            m_sink.warning(code::kIgnored, b.line, column,
                           cat("M", formatNumber(n.value, 6))
                               + " is not an M-code HexaMill knows; it was ignored.");
        }
        return n.end;
    }
    std::uint8_t &count = letter == 'G' ? b.gCount : b.mCount;
    if (count >= Block::kMaxCodes) {
        // Once per line and letter: the codes beyond the limit are not read anyway.
        const std::uint8_t once = letter == 'G' ? Block::kOnceManyG : Block::kOnceManyM;
        if (!(b.unsupportedKinds & once)) {
            b.unsupportedKinds |= once;
            m_sink.error(code::kModalConflict, b.line, b.column(offset),
                         std::string("More than ") + std::to_string(Block::kMaxCodes) + " " + letter
                             + " codes on one line.");
        }
        b.error = true;
        return n.end;
    }
    if (letter == 'G') {
        b.g[count] = static_cast<std::uint16_t>(tenths);
        b.gOffset[count] = offset;
    } else {
        b.m[count] = static_cast<std::uint16_t>(tenths);
        b.mOffset[count] = offset;
    }
    ++count;
    return n.end;
}

std::uint32_t Lexer::findContent(bool strict, std::uint32_t *column)
{
    const char *q = m_p;
    std::uint32_t found = 0;
    while (q < m_end && found == 0) {
        const char *lineStart = q;
        ++m_line;
        bool first = true;
        while (q < m_end && !isLineEnd(*q)) {
            const char c = *q;
            if (isBlank(c)) {
                ++q;
                continue;
            }
            if (!strict) {
                if (c == '(') {
                    while (q < m_end && !isLineEnd(*q) && *q != ')')
                        ++q;
                    if (q < m_end && *q == ')')
                        ++q;
                    first = false;
                    continue;
                }
                if (c == ';' || (c == '%' && first)) {
                    q = skipLine(q);
                    break;
                }
            }
            found = m_line;
            if (column)
                *column = static_cast<std::uint32_t>(q - lineStart) + 1;
            break;
        }
        q = endLine(skipLine(q));
    }
    // Count the remaining lines.
    while (q < m_end) {
        ++m_line;
        q = endLine(skipLine(q));
    }
    m_p = q;
    return found;
}

} // namespace hexamill::gcode
