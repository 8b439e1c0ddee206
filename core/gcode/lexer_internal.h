#pragma once

// Shared by the lexer's source files (lexer*.cpp) only: character classes and the number
// reader's inline core, which the word loop needs inlined for speed.

#include "gcode/lexer.h"

#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>

namespace hexamill::gcode::lex {

/// What a byte can start, for the line loop's one switch.
enum class CharClass : std::uint8_t {
    Other,       ///< printable ASCII with no meaning of its own ('@', '%', ')', ...)
    Blank,       ///< space, tab, form feed, vertical tab
    LineFeed,    ///< '\n'
    Return,      ///< '\r'
    Digit,       ///< '0' ... '9'
    Letter,      ///< 'A' ... 'Z', 'a' ... 'z'
    NumberStart, ///< '.', '+', '-'
    OpenParen,   ///< '(': a comment
    Semicolon,   ///< ';': a comment to the end of the line
    Hash,        ///< '#': a parameter
    OpenBracket, ///< '[': an expression
    Control,     ///< other bytes below 0x20, and DEL
    High,        ///< >= 0x80: UTF-8 lead or continuation byte
};

constexpr std::array<CharClass, 256> makeClassTable()
{
    std::array<CharClass, 256> t{};
    for (int i = 0; i < 256; ++i) {
        CharClass c = CharClass::Other;
        if (i < 0x20 || i == 0x7f)
            c = CharClass::Control;
        else if (i >= 0x80)
            c = CharClass::High;
        else if (i >= '0' && i <= '9')
            c = CharClass::Digit;
        else if ((i >= 'A' && i <= 'Z') || (i >= 'a' && i <= 'z'))
            c = CharClass::Letter;
        t[static_cast<std::size_t>(i)] = c;
    }
    t[' '] = t['\t'] = t['\f'] = t['\v'] = CharClass::Blank;
    t['\n'] = CharClass::LineFeed;
    t['\r'] = CharClass::Return;
    t['.'] = t['+'] = t['-'] = CharClass::NumberStart;
    t['('] = CharClass::OpenParen;
    t[';'] = CharClass::Semicolon;
    t['#'] = CharClass::Hash;
    t['['] = CharClass::OpenBracket;
    return t;
}
inline constexpr std::array<CharClass, 256> kClass = makeClassTable();

inline CharClass classOf(char c)
{
    return kClass[static_cast<unsigned char>(c)];
}
inline bool isDigit(char c)
{
    return static_cast<unsigned>(static_cast<unsigned char>(c) - '0') < 10u;
}
/// Blanks inside a number: LinuxCNC removes spaces and tabs before it reads numbers.
inline bool isNumberBlank(char c)
{
    return c == ' ' || c == '\t';
}
inline bool isBlank(char c)
{
    return classOf(c) == CharClass::Blank;
}
inline bool isLineEnd(char c)
{
    return c == '\n' || c == '\r';
}
inline const char *skipNumberBlanks(const char *q, const char *end)
{
    while (q < end && isNumberBlank(*q))
        ++q;
    return q;
}
inline char upper(char c)
{
    return static_cast<char>(c & ~0x20);
}

// Powers of ten exactly representable as doubles (10^22 is the largest).
inline constexpr double kPow10[]
    = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
inline constexpr std::uint64_t kMaxExactMantissa = std::uint64_t(1) << 53;

/// After a malformed number: skips what still belongs to it ("e-3", ",8128", ".3").
const char *skipNumberJunk(const char *q, const char *end);
/// The general reader: blanks allowed between all characters of the number ("1 0.5").
ScannedNumber scanSpacedNumber(const char *p, const char *end, bool integerCode);

/// The end of scanNumber once the digits are read: suffix checks and the conversion.
inline void finishNumber(ScannedNumber &n, const char *p, const char *last, const char *end,
                         std::uint64_t mantissa, int digits, int fraction, bool integerCode)
{
    n.end = last;
    n.digits = digits;
    n.fractionDigits = fraction;
    n.mantissa = mantissa;
    if (digits == 0) {
        n.status = NumberStatus::Missing;
        return;
    }
    // Exponents and decimal commas are recognised only directly after the digits ("1.5e-3",
    // "0,8128"); "X1 E5" is an X word and an E word.
    if (last < end && !integerCode) {
        const char c = *last;
        const char *r = last + 1;
        if ((c == 'e' || c == 'E') && r < end
            && (isDigit(*r) || ((*r == '-' || *r == '+') && r + 1 < end && isDigit(r[1])))) {
            n.status = NumberStatus::Exponent;
            n.end = skipNumberJunk(last, end);
            return;
        }
        if (c == ',' && r < end && isDigit(*r)) {
            n.status = NumberStatus::DecimalComma;
            n.end = skipNumberJunk(last, end);
            return;
        }
    }
    if (digits > kMaxNumberDigits) {
        n.status = NumberStatus::TooManyDigits;
        return;
    }
    if (digits <= 19 && mantissa <= kMaxExactMantissa && fraction <= 22) [[likely]] {
        // Clinger's fast path: both operands are exact, so one IEEE division rounds correctly.
        const double m = static_cast<double>(mantissa);
        n.value = fraction == 0 ? m : m / kPow10[fraction];
    } else {
        char buf[kMaxNumberDigits + 4];
        std::size_t len = 0;
        for (const char *s = p; s < last; ++s)
            if (isDigit(*s) || *s == '.')
                buf[len++] = *s;
        double v = 0.0;
        const auto r = std::from_chars(buf, buf + len, v);
        if (r.ec != std::errc()) {
            n.status = NumberStatus::TooManyDigits;
            return;
        }
        n.value = v;
    }
    if (n.negative)
        n.value = -n.value;
}

/// Reads a run of digits into `mantissa` (wrapping beyond 19 digits: the caller counts them).
inline const char *readDigits(const char *q, const char *end, std::uint64_t &mantissa)
{
    while (q < end) {
        const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(*q) - '0');
        if (d >= 10u)
            break;
        mantissa = mantissa * 10u + d;
        ++q;
    }
    return q;
}

/// Same, for a run that is known to end before the end of the text (see Lexer::m_digitStop).
inline const char *readDigitsUnchecked(const char *q, std::uint64_t &mantissa)
{
    for (;;) {
        const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(*q) - '0');
        if (d >= 10u)
            return q;
        mantissa = mantissa * 10u + d;
        ++q;
    }
}

/// The common case first: sign, digits, point, digits with no blanks inside.
inline ScannedNumber scanNumberInline(const char *p, const char *end, bool integerCode)
{
    ScannedNumber n;
    const char *q = p;
    if (q < end && (*q == '+' || *q == '-')) {
        n.negative = *q == '-';
        ++q;
    }
    std::uint64_t mantissa = 0;
    const char *digitsStart = q;
    q = readDigits(q, end, mantissa);
    int digits = static_cast<int>(q - digitsStart);
    int fraction = 0;
    if (q < end && *q == '.') {
        const char *f = ++q;
        q = readDigits(q, end, mantissa);
        fraction = static_cast<int>(q - f);
        digits += fraction;
    }
    if (q < end) {
        const char c = *q;
        // Blanks inside the number ("X 1 0"), a second point, no digits: the general reader
        // sorts it out (and reports the errors).
        if (c == '.' || digits == 0) [[unlikely]]
            return scanSpacedNumber(p, end, integerCode);
        if (isNumberBlank(c)) {
            const char *r = skipNumberBlanks(q, end);
            if (r < end && (isDigit(*r) || *r == '.')) [[unlikely]]
                return scanSpacedNumber(p, end, integerCode);
        }
    }
    finishNumber(n, p, q, end, mantissa, digits, fraction, integerCode);
    return n;
}

} // namespace hexamill::gcode::lex
