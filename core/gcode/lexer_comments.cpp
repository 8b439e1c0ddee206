// Comments: "( ... )" with LinuxCNC's operator messages "(MSG, text)", and "; ..." to the end
// of the line.

#include "gcode/lexer.h"
#include "gcode/lexer_internal.h"

namespace hexamill::gcode {

using namespace lex;

const char *Lexer::lexComment(Block &b, const char *q)
{
    const char *open = q;
    const char *text = ++q;
    b.content = true;
    for (;;) {
        if (q >= m_end || isLineEnd(*q)) {
            m_sink.error(code::kUnclosedComment, b.line, col(b, open),
                         "The comment that starts here is not closed with ')' on this line.");
            b.error = true;
            return q;
        }
        const char c = *q;
        if (c == ')')
            break;
        if (c == '(') {
            m_sink.error(code::kNestedComment, b.line, col(b, q),
                         "Comments cannot be nested: '(' inside a comment.");
            b.error = true;
            return skipLine(q);
        }
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            if (c == '\t' || c == '\f' || c == '\v') {
                ++q;
                continue;
            }
            return binary(b, q);
        }
        if (u >= 0x80) {
            const int len = utf8SequenceLength(q, m_end);
            if (len == 0) {
                q = invalidUtf8(b, q, true);
                continue;
            }
            b.nonAscii = true;
            q += len;
            continue;
        }
        ++q;
    }
    // (MSG, text): LinuxCNC's operator message.
    const char *s = text;
    while (s < q && isBlank(*s))
        ++s;
    // (DEBUG, ...), (PRINT, ...) with parameter values, (ABORT, ...): the language path's.
    // upper() folds letters only, so the comma is compared as it is.
    for (const std::string_view word :
         {std::string_view("DEBUG"), std::string_view("PRINT"), std::string_view("ABORT")}) {
        if (static_cast<std::size_t>(q - s) <= word.size() || s[word.size()] != ',')
            continue;
        bool same = true;
        for (std::size_t i = 0; i < word.size() && same; ++i)
            same = upper(s[i]) == word[i];
        if (same)
            b.language = true;
    }
    if (q - s >= 4 && upper(s[0]) == 'M' && upper(s[1]) == 'S' && upper(s[2]) == 'G'
        && s[3] == ',') {
        s += 4;
        while (s < q && isBlank(*s))
            ++s;
        const char *e = q;
        while (e > s && isBlank(e[-1]))
            --e;
        if (b.messageCount < Block::kMaxMessages) {
            b.messages[b.messageCount++]
                = TextSlice{s, static_cast<std::uint32_t>(e - s),
                            static_cast<std::uint32_t>(open - b.lineStart)};
        }
    }
    return q + 1;
}

const char *Lexer::lexLineComment(Block &b, const char *q)
{
    b.content = true;
    ++q;
    while (q < m_end && !isLineEnd(*q)) {
        const auto u = static_cast<unsigned char>(*q);
        if (u < 0x20 || u == 0x7f) {
            if (*q == '\t' || *q == '\f' || *q == '\v') {
                ++q;
                continue;
            }
            return binary(b, q);
        }
        if (u >= 0x80) {
            const int len = utf8SequenceLength(q, m_end);
            if (len == 0) {
                q = invalidUtf8(b, q, true);
                continue;
            }
            b.nonAscii = true;
            q += len;
            continue;
        }
        ++q;
    }
    return q;
}

} // namespace hexamill::gcode
