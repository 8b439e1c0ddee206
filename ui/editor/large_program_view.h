#pragma once

#include "hexamill/common/diagnostic.h"

#include <QAbstractScrollArea>
#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace hexamill::ui {

/// A program's bytes with the start of every line: what the large-program view shows. Lines
/// end where the parser ends them (LF, CR LF or a lone CR), so line numbers agree with the
/// diagnostics. Built in well under a second for hundreds of megabytes, off the GUI thread.
struct LineIndexedText
{
    QByteArray bytes;
    std::vector<std::uint32_t> starts; ///< first byte of each line, then bytes.size()
    int longestLine = 0;               ///< bytes of the longest line (for the scroll width)

    int lineCount() const { return int(starts.size()) - 1; }
    /// Line `index` (0-based) without its line end, decoded as UTF-8 (invalid bytes replaced).
    QString line(int index) const;

    static std::shared_ptr<const LineIndexedText> fromBytes(QByteArray bytes);
    /// Reads and indexes a file (any thread). Null with `error` set when it cannot be read.
    static std::shared_ptr<const LineIndexedText> load(const QString &path, QString *error);
};

/// Read-only view of a program too large for the text editor (a QTextDocument of a million
/// lines takes tens of seconds to build and freezes the window): paints only the visible lines
/// straight from the file's bytes, so opening, scrolling and jumping are immediate at any size.
/// Same gutter as the editor (line numbers, diagnostic markers), the cursor's line, the line
/// being executed, and the lines with diagnostics underlined.
class LargeProgramView : public QAbstractScrollArea
{
    Q_OBJECT

public:
    explicit LargeProgramView(QWidget *parent = nullptr);
    ~LargeProgramView() override;

    void setText(std::shared_ptr<const LineIndexedText> text);
    const LineIndexedText *text() const { return m_text.get(); }
    int lineCount() const { return m_text ? m_text->lineCount() : 0; }

    void setDiagnostics(const std::vector<Diagnostic> &diagnostics);
    /// The line the machine executes (0 = none); scrolls to it when `follow` is on.
    void setExecutingLine(int line);
    void setFollowExecution(bool follow) { m_follow = follow; }
    /// Makes a line (1-based) the current one and shows it, centred.
    void goToLine(int line, int column = 1);
    int currentLine() const { return m_currentLine; }
    int firstVisibleLine() const; ///< 1-based

signals:
    /// The current line changed (click or keys).
    void cursorLineChanged(int line);

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    bool viewportEvent(QEvent *event) override;

private:
    int lineHeight() const;
    int gutterWidth() const;
    int visibleLines() const;
    void updateScrollBars();
    void setCurrentLine(int line, bool ensureVisible);
    void ensureVisible(int line, bool centre);

    std::shared_ptr<const LineIndexedText> m_text;
    std::vector<Diagnostic> m_diagnostics; ///< sorted by line
    int m_currentLine = 1;
    int m_executingLine = 0;
    bool m_follow = true;
};

} // namespace hexamill::ui
