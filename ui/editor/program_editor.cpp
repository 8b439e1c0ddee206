#include "ui/editor/program_editor.h"

#include "ui/editor/gcode_highlighter.h"
#include "ui/editor/line_diagnostics.h"

#include <QFontDatabase>
#include <QPaintEvent>
#include <QPainter>
#include <QScrollBar>
#include <QTextBlock>

#include <algorithm>

namespace hexamill::ui {

namespace {

class Gutter : public QWidget
{
public:
    explicit Gutter(ProgramEditor *editor)
        : QWidget(editor)
        , m_editor(editor)
    {}
    QSize sizeHint() const override { return {m_editor->gutterWidth(), 0}; }

protected:
    void paintEvent(QPaintEvent *event) override { m_editor->paintGutter(event); }

private:
    ProgramEditor *m_editor;
};

/// Diagnostics listed for the editor at most (underlines of a million would be useless and slow).
constexpr std::size_t kMaxUnderlines = 2000;

} // namespace

ProgramEditor::ProgramEditor(QWidget *parent)
    : QPlainTextEdit(parent)
{
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setLineWrapMode(QPlainTextEdit::NoWrap);
    setTabChangesFocus(false);
    m_gutter = new Gutter(this);
    connect(this, &QPlainTextEdit::blockCountChanged, this, &ProgramEditor::updateGutterWidth);
    connect(this, &QPlainTextEdit::updateRequest, this, &ProgramEditor::updateGutter);
    connect(this, &QPlainTextEdit::cursorPositionChanged, this, [this] {
        const int line = currentLine();
        if (line != m_lastCursorLine) {
            m_lastCursorLine = line;
            emit cursorLineChanged(line);
        }
        updateSelections();
    });
    updateGutterWidth();
}

ProgramEditor::~ProgramEditor() = default;

void ProgramEditor::attachDocument(QTextDocument *document)
{
    delete m_highlighter;
    m_highlighter = nullptr;
    setDocument(document);
    if (document->blockCount() <= GcodeHighlighter::kMaxBlocks)
        m_highlighter = new GcodeHighlighter(
            document, GcodeHighlighter::themeFor(palette().color(QPalette::Base)));
    m_diagnostics.clear();
    m_diagnosticSelections.clear();
    m_executingLine = 0;
    updateGutterWidth();
    updateSelections();
}

bool ProgramEditor::highlighterActive() const
{
    return m_highlighter != nullptr;
}

GcodeHighlighter *ProgramEditor::highlighter() const
{
    return m_highlighter;
}

void ProgramEditor::changeEvent(QEvent *event)
{
    QPlainTextEdit::changeEvent(event);
    // A light or dark palette (the system's colour scheme, or one set by the application):
    // the colours follow the text background.
    if (event->type() == QEvent::PaletteChange && m_highlighter)
        m_highlighter->setTheme(GcodeHighlighter::themeFor(palette().color(QPalette::Base)));
}

int ProgramEditor::currentLine() const
{
    return textCursor().blockNumber() + 1;
}

int ProgramEditor::gutterWidth() const
{
    int digits = 1;
    for (int n = std::max(1, blockCount()); n >= 10; n /= 10)
        ++digits;
    return 16 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * std::max(digits, 3);
}

void ProgramEditor::updateGutterWidth()
{
    setViewportMargins(gutterWidth(), 0, 0, 0);
}

void ProgramEditor::updateGutter(const QRect &rect, int dy)
{
    if (dy)
        m_gutter->scroll(0, dy);
    else
        m_gutter->update(0, rect.y(), m_gutter->width(), rect.height());
}

void ProgramEditor::resizeEvent(QResizeEvent *event)
{
    QPlainTextEdit::resizeEvent(event);
    const QRect cr = contentsRect();
    m_gutter->setGeometry(QRect(cr.left(), cr.top(), gutterWidth(), cr.height()));
}

void ProgramEditor::paintGutter(QPaintEvent *event)
{
    QPainter p(m_gutter);
    p.fillRect(event->rect(), palette().color(QPalette::AlternateBase));
    QTextBlock block = firstVisibleBlock();
    int number = block.blockNumber() + 1;
    int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
    int bottom = top + qRound(blockBoundingRect(block).height());
    const int h = fontMetrics().height();
    while (block.isValid() && top <= event->rect().bottom()) {
        if (block.isVisible() && bottom >= event->rect().top()) {
            if (number == m_executingLine)
                p.fillRect(0, top, m_gutter->width(), h, QColor(0x3d, 0x8b, 0xfd, 90));
            const int worst = worstSeverityOnLine(m_diagnostics, number);
            if (worst >= 0) {
                p.setBrush(severityColor(worst));
                p.setPen(Qt::NoPen);
                p.drawEllipse(QPointF(6, top + h / 2.0), 3.5, 3.5);
            }
            p.setPen(number == currentLine() ? palette().color(QPalette::Text)
                                             : palette().color(QPalette::PlaceholderText));
            p.drawText(0, top, m_gutter->width() - 4, h, Qt::AlignRight | Qt::AlignVCenter,
                       QString::number(number));
        }
        block = block.next();
        top = bottom;
        bottom = top + qRound(blockBoundingRect(block).height());
        ++number;
    }
}

void ProgramEditor::setDiagnostics(const std::vector<Diagnostic> &diagnostics)
{
    m_diagnostics = diagnostics;
    std::stable_sort(m_diagnostics.begin(), m_diagnostics.end(),
                     [](const Diagnostic &a, const Diagnostic &b) { return a.line < b.line; });
    m_diagnosticSelections.clear();
    QTextDocument *doc = document();
    std::size_t n = 0;
    for (const Diagnostic &d : m_diagnostics) {
        if (d.line == 0 || d.severity == Severity::Note)
            continue;
        if (++n > kMaxUnderlines)
            break;
        const QTextBlock block = doc->findBlockByNumber(int(d.line) - 1);
        if (!block.isValid())
            continue;
        QTextEdit::ExtraSelection sel;
        sel.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        sel.format.setUnderlineColor(d.severity == Severity::Error ? QColor(0xd0, 0x30, 0x30)
                                                                   : QColor(0xe0, 0x9a, 0x10));
        sel.format.setToolTip(QString::fromStdString(d.code + ": " + d.message));
        QTextCursor c(block);
        const int col = std::clamp(int(d.column) - 1, 0, std::max(0, block.length() - 1));
        c.setPosition(block.position() + col);
        // Underline the word at the column (to the next space), or the whole line.
        const QString text = block.text();
        int end = col;
        while (end < text.size() && !text.at(end).isSpace())
            ++end;
        if (end == col)
            end = int(text.size());
        c.setPosition(block.position() + std::max(end, col + 1), QTextCursor::KeepAnchor);
        sel.cursor = c;
        m_diagnosticSelections.push_back(sel);
    }
    updateSelections();
    m_gutter->update();
}

void ProgramEditor::setExecutingLine(int line)
{
    if (line == m_executingLine)
        return;
    m_executingLine = line;
    if (line > 0 && m_follow) {
        const QTextBlock block = document()->findBlockByNumber(line - 1);
        if (block.isValid()) {
            // Scroll without moving the operator's cursor.
            const int first = firstVisibleBlock().blockNumber();
            const int visible
                = std::max(1, viewport()->height() / std::max(1, fontMetrics().height()));
            if (line - 1 < first || line - 1 >= first + visible - 2)
                verticalScrollBar()->setValue(std::max(0, line - 1 - visible / 3));
        }
    }
    updateSelections();
    m_gutter->update();
}

void ProgramEditor::goToLine(int line, int column)
{
    const QTextBlock block = document()->findBlockByNumber(std::max(0, line - 1));
    if (!block.isValid())
        return;
    QTextCursor c(block);
    c.setPosition(block.position() + std::clamp(column - 1, 0, std::max(0, block.length() - 1)));
    setTextCursor(c);
    centerCursor();
    setFocus(Qt::OtherFocusReason);
}

void ProgramEditor::updateSelections()
{
    QList<QTextEdit::ExtraSelection> all;
    // The cursor's line, faintly.
    QTextEdit::ExtraSelection current;
    current.format.setBackground(palette().color(QPalette::AlternateBase));
    current.format.setProperty(QTextFormat::FullWidthSelection, true);
    current.cursor = textCursor();
    current.cursor.clearSelection();
    all.push_back(current);
    if (m_executingLine > 0) {
        const QTextBlock block = document()->findBlockByNumber(m_executingLine - 1);
        if (block.isValid()) {
            QTextEdit::ExtraSelection exec;
            exec.format.setBackground(QColor(0x3d, 0x8b, 0xfd, 70));
            exec.format.setProperty(QTextFormat::FullWidthSelection, true);
            exec.cursor = QTextCursor(block);
            all.push_back(exec);
        }
    }
    all.append(m_diagnosticSelections);
    setExtraSelections(all);
}

} // namespace hexamill::ui
