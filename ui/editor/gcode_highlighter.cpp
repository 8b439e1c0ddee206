#include "ui/editor/gcode_highlighter.h"

#include <QColor>
#include <QFont>

namespace hexamill::ui {

namespace {

/// How a line ends, kept as its block state for the next line.
enum class BlockState : int {
    Code = 0,    ///< in words (or nothing)
    Comment = 1, ///< inside a ( comment that the line does not close
};

} // namespace

GcodeHighlighter::GcodeHighlighter(QTextDocument *document)
    : QSyntaxHighlighter(document)
{
    m_g.setForeground(QColor(0x1f, 0x5f, 0xbf));
    m_g.setFontWeight(QFont::Bold);
    m_m.setForeground(QColor(0x8a, 0x2b, 0xb0));
    m_m.setFontWeight(QFont::Bold);
    m_axis.setForeground(QColor(0x1b, 0x7a, 0x3a));
    m_arc.setForeground(QColor(0x0f, 0x80, 0x80));
    m_feed.setForeground(QColor(0xc0, 0x60, 0x00));
    m_tool.setForeground(QColor(0x8b, 0x55, 0x2b));
    m_number.setForeground(QColor(0x88, 0x88, 0x88));
    m_comment.setForeground(QColor(0x80, 0x80, 0x80));
    m_comment.setFontItalic(true);
    m_unsupported.setForeground(QColor(0xc0, 0x20, 0x20));
    m_unsupported.setUnderlineStyle(QTextCharFormat::DotLine);
}

const QTextCharFormat *GcodeHighlighter::wordFormat(QChar letter) const
{
    switch (letter.toUpper().toLatin1()) {
    case 'G':
        return &m_g;
    case 'M':
        return &m_m;
    case 'X':
    case 'Y':
    case 'Z':
    case 'A':
    case 'B':
    case 'C':
        return &m_axis;
    case 'I':
    case 'J':
    case 'K':
    case 'R':
    case 'P':
    case 'Q':
        return &m_arc;
    case 'F':
    case 'S':
        return &m_feed;
    case 'T':
    case 'H':
    case 'D':
    case 'L':
        return &m_tool;
    case 'N':
        return &m_number;
    case 'O':
        return &m_unsupported;
    default:
        return nullptr;
    }
}

void GcodeHighlighter::highlightBlock(const QString &text)
{
    // A single pass, like the parser: comments first, then letter + number words.
    const int n = int(text.size());
    int i = 0;
    BlockState state
        = previousBlockState() == int(BlockState::Comment) ? BlockState::Comment : BlockState::Code;
    while (i < n) {
        const QChar c = text.at(i);
        if (state == BlockState::Comment || c == QLatin1Char('(')) {
            const int start = i;
            const int close = text.indexOf(QLatin1Char(')'), i);
            const int end = close < 0 ? n : close + 1;
            setFormat(start, end - start, m_comment);
            state = close < 0 ? BlockState::Comment : BlockState::Code;
            i = end;
            continue;
        }
        if (c == QLatin1Char(';')) {
            setFormat(i, n - i, m_comment);
            break;
        }
        if (c == QLatin1Char('#') || c == QLatin1Char('[')) {
            setFormat(i, 1, m_unsupported);
            ++i;
            continue;
        }
        if (!c.isLetter()) {
            ++i;
            continue;
        }
        // Word: letter, optional spaces, number.
        int j = i + 1;
        while (j < n
               && (text.at(j).isDigit() || text.at(j) == QLatin1Char('.')
                   || text.at(j) == QLatin1Char('-') || text.at(j) == QLatin1Char('+')
                   || text.at(j) == QLatin1Char(' ')))
            ++j;
        if (const QTextCharFormat *format = wordFormat(c))
            setFormat(i, j - i, *format);
        i = j;
    }
    setCurrentBlockState(int(state));
}

} // namespace hexamill::ui
