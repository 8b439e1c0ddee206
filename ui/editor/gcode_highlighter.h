#pragma once

#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace hexamill::ui {

/// Colours G-code: G and M words, axis words, arc words, feed/speed/tool words, line numbers,
/// comments and messages, and constructs HexaMill does not run (O-words, parameters).
class GcodeHighlighter : public QSyntaxHighlighter
{
    Q_OBJECT

public:
    explicit GcodeHighlighter(QTextDocument *document = nullptr);

    /// Programs with more lines than this are not coloured: QSyntaxHighlighter colours a whole
    /// document in one go, which would freeze the UI on CAM output of millions of lines.
    static constexpr int kMaxBlocks = 100000;

protected:
    void highlightBlock(const QString &text) override;

private:
    /// The colour of a word by its letter (null: not coloured).
    const QTextCharFormat *wordFormat(QChar letter) const;

    QTextCharFormat m_g, m_m, m_axis, m_arc, m_feed, m_tool, m_number, m_comment, m_unsupported;
};

} // namespace hexamill::ui
