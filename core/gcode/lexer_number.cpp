// Numbers as LinuxCNC reads them: the general (spaced) reader and the codes in tenths. The
// common case is inline in lexer_internal.h.

#include "gcode/lexer.h"
#include "gcode/lexer_internal.h"

namespace hexamill::gcode {

namespace lex {

/// After a malformed number: skips what still belongs to it ("e-3", ",8128", ".3").
const char *skipNumberJunk(const char *q, const char *end)
{
    while (q < end) {
        const char c = *q;
        if (isDigit(c) || c == '.' || c == ',' || c == '+' || c == '-' || c == 'e' || c == 'E'
            || isNumberBlank(c)) {
            if (isNumberBlank(c)) {
                const char *r = skipNumberBlanks(q, end);
                if (r < end && (isDigit(*r) || *r == '.' || *r == ','))
                    q = r;
                else
                    break;
            } else {
                ++q;
            }
            continue;
        }
        break;
    }
    return q;
}

/// The general reader: blanks allowed between all characters of the number ("1 0.5").
ScannedNumber scanSpacedNumber(const char *p, const char *end, bool integerCode)
{
    ScannedNumber n;
    const char *q = skipNumberBlanks(p, end);
    if (q < end && (*q == '+' || *q == '-')) {
        n.negative = *q == '-';
        q = skipNumberBlanks(q + 1, end);
    }
    std::uint64_t mantissa = 0;
    int digits = 0;
    int fraction = 0;
    bool point = false;
    const char *last = q; // just after the last character of the number
    while (q < end) {
        const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(*q) - '0');
        if (d < 10u) {
            mantissa = mantissa * 10u + d; // wraps beyond 19 digits: then the slow path is used
            ++digits;
            fraction += point;
            last = ++q;
            continue;
        }
        if (*q == '.') {
            if (point) {
                n.status = NumberStatus::TwoPoints;
                n.end = skipNumberJunk(q, end);
                return n;
            }
            point = true;
            last = ++q;
            continue;
        }
        if (isNumberBlank(*q)) {
            const char *r = skipNumberBlanks(q, end);
            if (r < end && (isDigit(*r) || *r == '.')) {
                q = r;
                continue;
            }
        }
        break;
    }
    finishNumber(n, p, last, end, mantissa, digits, fraction, integerCode);
    return n;
}

} // namespace lex

using namespace lex;

ScannedNumber scanNumber(const char *p, const char *end, bool integerCode)
{
    return scanNumberInline(p, end, integerCode);
}

int codeTenths(const ScannedNumber &n)
{
    if (n.status != NumberStatus::Ok || n.negative || n.digits > 19)
        return -1;
    std::uint64_t tenths = 0;
    if (n.fractionDigits == 0) {
        if (n.mantissa > 6553u)
            return -1;
        tenths = n.mantissa * 10u;
    } else {
        std::uint64_t divisor = 1;
        for (int i = 1; i < n.fractionDigits; ++i)
            divisor *= 10u;
        if (n.mantissa % divisor != 0)
            return -1;
        tenths = n.mantissa / divisor;
    }
    if (tenths > 65535u)
        return -1;
    return static_cast<int>(tenths);
}

} // namespace hexamill::gcode
