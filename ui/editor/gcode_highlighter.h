#pragma once

#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace hexamill::ui {

/// Colours G-code: G and M words, axis words, arc words, feed/speed/tool words, line numbers,
/// comments, and the RS274/NGC language - parameters (#1, #<name>, #<_global>), expressions
/// (brackets, operators, function names), O-words (label and keyword) and the operator
/// message comments (MSG, DEBUG, PRINT; ABORT on its own). What is malformed (an unknown
/// O-word keyword or expression word, a stray ']') is marked as wrong.
class GcodeHighlighter : public QSyntaxHighlighter
{
    Q_OBJECT

public:
    /// The kinds of text coloured, one format each.
    enum class Token {
        GWord,
        MWord,
        Axis,
        Arc,
        Feed,
        Tool,
        LineNumber,
        Comment,
        Unsupported, ///< malformed or unknown: red, dotted underline
        Parameter,   ///< #1, #<name>, #<_global> (and the # of ##1, #[...])
        Bracket,     ///< [ ] of an expression
        Operator,    ///< + - * / ** MOD EQ NE GT GE LT LE AND OR XOR, and = of an assignment
        Function,    ///< ABS ACOS ASIN ATAN COS EXP FIX FUP ROUND LN SIN SQRT TAN EXISTS
        OLabel,      ///< o100, o<name>
        OKeyword,    ///< sub endsub call return if elseif else endif while endwhile do ...
        Message,     ///< (MSG, ...) (DEBUG, ...) (PRINT, ...)
        Abort,       ///< (ABORT, ...): the program stops there
        Count
    };
    /// Colours for a light or a dark editor background (ProgramEditor picks by its palette).
    enum class Theme { Light, Dark };

    explicit GcodeHighlighter(QTextDocument *document = nullptr, Theme theme = Theme::Light);

    /// Programs with more lines than this are not coloured: QSyntaxHighlighter colours a whole
    /// document in one go, which would freeze the UI on CAM output of millions of lines.
    static constexpr int kMaxBlocks = 100000;

    Theme theme() const { return m_theme; }
    /// Switches the colours and colours the document again (when the theme changes).
    void setTheme(Theme theme);
    const QTextCharFormat &format(Token token) const { return m_formats[int(token)]; }
    /// The theme for an editor whose text background is `base`.
    static Theme themeFor(const QColor &base);

protected:
    void highlightBlock(const QString &text) override;

private:
    /// The colour of a word by its letter (null: not coloured).
    const QTextCharFormat *wordFormat(QChar letter) const;
    void set(int start, int length, Token token) { setFormat(start, length, format(token)); }
    int comment(const QString &text, int i);
    int parameter(const QString &text, int i);
    int oword(const QString &text, int i);
    /// A function name at i followed by '[' (outside or inside brackets): its length, else 0.
    static int functionAt(const QString &text, int i);

    Theme m_theme = Theme::Light;
    QTextCharFormat m_formats[int(Token::Count)];
};

} // namespace hexamill::ui
