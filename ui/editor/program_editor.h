#pragma once

#include "hexamill/common/diagnostic.h"

#include <QPlainTextEdit>

#include <vector>

namespace hexamill::ui {

class GcodeHighlighter;

/// The program editor: line numbers with diagnostic markers, G-code colouring, diagnostics
/// underlined in the text (errors red, warnings amber), the line being executed highlighted
/// while a program runs, and the cursor's line reported for the 3D view.
class ProgramEditor : public QPlainTextEdit
{
    Q_OBJECT

public:
    explicit ProgramEditor(QWidget *parent = nullptr);
    ~ProgramEditor() override;

    /// Attaches the editor (and the highlighter, for programs that are not huge) to a document.
    void attachDocument(QTextDocument *document);
    void setDiagnostics(const std::vector<Diagnostic> &diagnostics);
    /// The line the machine executes (0 = none); scrolls to it when `follow` is on.
    void setExecutingLine(int line);
    int executingLine() const { return m_executingLine; }
    void setFollowExecution(bool follow) { m_follow = follow; }
    /// Moves the cursor to a line (and column) and shows it.
    void goToLine(int line, int column = 1);
    int currentLine() const;
    bool highlighterActive() const;
    /// The highlighter (null for huge programs), for tests.
    GcodeHighlighter *highlighter() const;

    // For the line-number gutter.
    int gutterWidth() const;
    void paintGutter(QPaintEvent *event);

signals:
    /// The cursor moved to another line.
    void cursorLineChanged(int line);

protected:
    void changeEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void updateGutterWidth();
    void updateGutter(const QRect &rect, int dy);
    void updateSelections();

    QWidget *m_gutter = nullptr;
    GcodeHighlighter *m_highlighter = nullptr;
    std::vector<Diagnostic> m_diagnostics;
    QList<QTextEdit::ExtraSelection> m_diagnosticSelections;
    int m_executingLine = 0;
    int m_lastCursorLine = 0;
    bool m_follow = true;
};

} // namespace hexamill::ui
