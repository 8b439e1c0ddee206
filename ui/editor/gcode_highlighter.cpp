#include "ui/editor/gcode_highlighter.h"

#include <QColor>
#include <QFont>

#include <array>

namespace hexamill::ui {

namespace {

using Token = GcodeHighlighter::Token;

/// One format's look: foreground, optional background (0: none), weight and style.
struct Look
{
    QRgb light, dark;
    QRgb lightBackground = 0, darkBackground = 0;
    bool bold = false, italic = false, dotted = false;
};

/// The colours of every token, by Token. Light: on a white base; dark: on a base near #2b2b2b.
/// Every foreground keeps a contrast of at least 4.5:1 to its background (WCAG AA for text;
/// tests/ui/tst_ngc.cpp checks it). Hues: the G-code words keep theirs; the language gets
/// the free ones - parameters crimson, O-words gold, functions cyan, operators and brackets
/// slate, messages on an amber band, ABORT on a red one.
const std::array<Look, int(Token::Count)> &looks()
{
    static const std::array<Look, int(Token::Count)> table = {{
        {0x1f5fbf, 0x7ab0ff, 0, 0, true},                      // GWord
        {0x8a2bb0, 0xd090ff, 0, 0, true},                      // MWord
        {0x1b7a3a, 0x72d08c},                                  // Axis
        {0x0b7575, 0x52d0d0},                                  // Arc
        {0xb35900, 0xffa650},                                  // Feed
        {0x8b552b, 0xdaa56e},                                  // Tool
        {0x737373, 0x9a9a9a},                                  // LineNumber
        {0x707070, 0xa0a0a0, 0, 0, false, true},               // Comment
        {0xc02020, 0xff7070, 0, 0, false, false, true},        // Unsupported
        {0xad1457, 0xff80b5},                                  // Parameter
        {0x455a64, 0xb0bec5, 0, 0, true},                      // Bracket
        {0x263238, 0xe0e6ea, 0, 0, true},                      // Operator
        {0x00707a, 0x5fdbe8, 0, 0, false, true},               // Function
        {0x7a5c00, 0xe6c450},                                  // OLabel
        {0x7a5c00, 0xe6c450, 0, 0, true},                      // OKeyword
        {0x5a4000, 0xffe39a, 0xfff1c4, 0x4a3c0c, false, true}, // Message
        {0x8a1010, 0xffb8b0, 0xffd9d5, 0x5c1c1c, true, true},  // Abort
    }};
    return table;
}

const char *const kOperatorWords[]
    = {"MOD", "EQ", "NE", "GT", "GE", "LT", "LE", "AND", "OR", "XOR"};
const char *const kFunctions[] = {"ABS", "ACOS",  "ASIN", "ATAN", "COS",  "EXP", "FIX",
                                  "FUP", "ROUND", "LN",   "SIN",  "SQRT", "TAN", "EXISTS"};
const char *const kOKeywords[]
    = {"SUB",   "ENDSUB",   "CALL", "RETURN", "IF",        "ELSEIF", "ELSE",    "ENDIF",
       "WHILE", "ENDWHILE", "DO",   "REPEAT", "ENDREPEAT", "BREAK",  "CONTINUE"};

template<std::size_t N>
bool isOneOf(const QString &upper, const char *const (&words)[N])
{
    for (const char *w : words)
        if (upper == QLatin1String(w))
            return true;
    return false;
}

bool isBlank(QChar c)
{
    return c == QLatin1Char(' ') || c == QLatin1Char('\t');
}

int skipBlanks(const QString &text, int i)
{
    while (i < text.size() && isBlank(text.at(i)))
        ++i;
    return i;
}

/// The end of the run of ASCII letters at i.
int lettersEnd(const QString &text, int i)
{
    while (i < text.size() && text.at(i).isLetter() && text.at(i).unicode() < 0x80)
        ++i;
    return i;
}

/// The end of a parameter reference at i ('#' at text[i]): "#123", "#<name>", or just '#'
/// before '#' or '[' (##1, #[1+2]); -1 when nothing a parameter can be follows.
int parameterEnd(const QString &text, int i)
{
    const int n = int(text.size());
    int j = skipBlanks(text, i + 1);
    if (j < n && text.at(j) == QLatin1Char('<')) {
        const int close = text.indexOf(QLatin1Char('>'), j);
        return close < 0 ? -1 : close + 1;
    }
    if (j < n && text.at(j).isDigit()) {
        while (j < n && (text.at(j).isDigit() || text.at(j) == QLatin1Char('.')))
            ++j;
        return j;
    }
    if (j < n && (text.at(j) == QLatin1Char('#') || text.at(j) == QLatin1Char('[')))
        return i + 1;
    return -1;
}

} // namespace

GcodeHighlighter::GcodeHighlighter(QTextDocument *document, Theme theme)
    : QSyntaxHighlighter(document)
{
    setTheme(theme);
}

GcodeHighlighter::Theme GcodeHighlighter::themeFor(const QColor &base)
{
    return base.lightnessF() < 0.5 ? Theme::Dark : Theme::Light;
}

void GcodeHighlighter::setTheme(Theme theme)
{
    const bool changed = theme != m_theme;
    m_theme = theme;
    const bool dark = theme == Theme::Dark;
    for (int t = 0; t < int(Token::Count); ++t) {
        const Look &look = looks()[std::size_t(t)];
        QTextCharFormat f;
        f.setForeground(QColor::fromRgb(dark ? look.dark : look.light));
        if (const QRgb bg = dark ? look.darkBackground : look.lightBackground)
            f.setBackground(QColor::fromRgb(bg));
        if (look.bold)
            f.setFontWeight(QFont::Bold);
        if (look.italic)
            f.setFontItalic(true);
        if (look.dotted)
            f.setUnderlineStyle(QTextCharFormat::DotLine);
        m_formats[t] = f;
    }
    if (changed)
        rehighlight();
}

const QTextCharFormat *GcodeHighlighter::wordFormat(QChar letter) const
{
    switch (letter.toUpper().toLatin1()) {
    case 'G':
        return &format(Token::GWord);
    case 'M':
        return &format(Token::MWord);
    case 'X':
    case 'Y':
    case 'Z':
    case 'A':
    case 'B':
    case 'C':
        return &format(Token::Axis);
    case 'I':
    case 'J':
    case 'K':
    case 'R':
    case 'P':
    case 'Q':
        return &format(Token::Arc);
    case 'F':
    case 'S':
        return &format(Token::Feed);
    case 'T':
    case 'H':
    case 'D':
    case 'L':
        return &format(Token::Tool);
    case 'N':
        return &format(Token::LineNumber);
    default:
        return nullptr;
    }
}

int GcodeHighlighter::functionAt(const QString &text, int i)
{
    const int end = lettersEnd(text, i);
    if (end - i < 2 || !isOneOf(text.mid(i, end - i).toUpper(), kFunctions))
        return 0;
    const int next = skipBlanks(text, end);
    return next < text.size() && text.at(next) == QLatin1Char('[') ? end - i : 0;
}

int GcodeHighlighter::comment(const QString &text, int i)
{
    // LinuxCNC's rule for messages: blanks, the keyword in any case, then the comma at once
    // ("(msg ,x)" is a plain comment). DEBUG, PRINT and ABORT put in the parameters' values.
    const int n = int(text.size());
    const int close = text.indexOf(QLatin1Char(')'), i + 1);
    const int end = close < 0 ? n : close + 1;
    Token kind = Token::Comment;
    bool substitutes = false;
    const int k = skipBlanks(text, i + 1);
    const int e = lettersEnd(text, k);
    if (e < end && text.at(e) == QLatin1Char(',')) {
        const QString word = text.mid(k, e - k).toUpper();
        if (word == QLatin1String("MSG")) {
            kind = Token::Message;
        } else if (word == QLatin1String("DEBUG") || word == QLatin1String("PRINT")) {
            kind = Token::Message;
            substitutes = true;
        } else if (word == QLatin1String("ABORT")) {
            kind = Token::Abort;
            substitutes = true;
        }
    }
    set(i, end - i, kind);
    if (substitutes) {
        // The references keep the message's band, in the parameters' colour.
        QTextCharFormat ref = format(kind);
        ref.setForeground(format(Token::Parameter).foreground());
        for (int j = text.indexOf(QLatin1Char('#'), i); j >= 0 && j < end;
             j = text.indexOf(QLatin1Char('#'), j + 1)) {
            const int refEnd = parameterEnd(text, j);
            if (refEnd > j && refEnd <= end && text.at(refEnd - 1) != QLatin1Char('#')) {
                setFormat(j, refEnd - j, ref);
                j = refEnd - 1;
            }
        }
    }
    return end;
}

int GcodeHighlighter::parameter(const QString &text, int i)
{
    const int e = parameterEnd(text, i);
    if (e < 0) {
        set(i, 1, Token::Unsupported);
        return i + 1;
    }
    set(i, e - i, Token::Parameter);
    return e;
}

int GcodeHighlighter::oword(const QString &text, int i)
{
    // o100 keyword / o<name> keyword; the rest of the line (call arguments, conditions) is
    // coloured as usual after it.
    const int n = int(text.size());
    int j = skipBlanks(text, i + 1);
    if (j < n && text.at(j) == QLatin1Char('<')) {
        const int close = text.indexOf(QLatin1Char('>'), j);
        if (close < 0) {
            set(i, n - i, Token::Unsupported);
            return n;
        }
        j = close + 1;
    } else if (j < n && text.at(j).isDigit()) {
        while (j < n && text.at(j).isDigit())
            ++j;
    } else {
        set(i, 1, Token::Unsupported);
        return i + 1;
    }
    set(i, j - i, Token::OLabel);
    const int k = skipBlanks(text, j);
    const int e = lettersEnd(text, k);
    if (e == k)
        return k; // a label without keyword: the parser says what is missing
    set(k, e - k,
        isOneOf(text.mid(k, e - k).toUpper(), kOKeywords) ? Token::OKeyword : Token::Unsupported);
    return e;
}

void GcodeHighlighter::highlightBlock(const QString &text)
{
    // A single pass over the line, like the parser: comments, parameters, expressions (with
    // their depth, since words inside brackets are operators and functions), O-words, then
    // letter + number words. Comments end with the line, as in the parser ("( ..." not closed
    // is an error there, and the next line is code again).
    const int n = int(text.size());
    int i = 0;
    int depth = 0; // bracket nesting
    while (i < n) {
        const QChar c = text.at(i);
        if (c == QLatin1Char('(')) {
            i = comment(text, i);
            continue;
        }
        if (c == QLatin1Char(';')) {
            set(i, n - i, Token::Comment);
            break;
        }
        if (c == QLatin1Char('#')) {
            i = parameter(text, i);
            continue;
        }
        if (c == QLatin1Char('[')) {
            set(i, 1, Token::Bracket);
            ++depth;
            ++i;
            continue;
        }
        if (c == QLatin1Char(']')) {
            set(i, 1, depth > 0 ? Token::Bracket : Token::Unsupported);
            depth = std::max(0, depth - 1);
            ++i;
            continue;
        }
        if (c.isLetter() && c.unicode() < 0x80) {
            if (const int f = functionAt(text, i)) {
                set(i, f, Token::Function);
                i += f;
                continue;
            }
        }
        if (depth > 0) {
            // Inside an expression: operators, function names, numbers, parameters.
            if (c == QLatin1Char('*')) {
                const int len = i + 1 < n && text.at(i + 1) == QLatin1Char('*') ? 2 : 1;
                set(i, len, Token::Operator);
                i += len;
                continue;
            }
            if (c == QLatin1Char('+') || c == QLatin1Char('-') || c == QLatin1Char('/')) {
                set(i, 1, Token::Operator);
                ++i;
                continue;
            }
            if (c.isLetter()) {
                const int e = std::max(i + 1, lettersEnd(text, i));
                set(i, e - i,
                    isOneOf(text.mid(i, e - i).toUpper(), kOperatorWords) ? Token::Operator
                                                                          : Token::Unsupported);
                i = e;
                continue;
            }
            ++i;
            continue;
        }
        if (c == QLatin1Char('=')) {
            set(i, 1, Token::Operator); // #1 = ...
            ++i;
            continue;
        }
        if (c == QLatin1Char('o') || c == QLatin1Char('O')) {
            i = oword(text, i);
            continue;
        }
        if (!c.isLetter()) {
            ++i;
            continue;
        }
        // Word: letter, optional spaces, number (a value given by a parameter or an expression
        // is coloured by the cases above on the next pass).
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
    setCurrentBlockState(0);
}

} // namespace hexamill::ui
