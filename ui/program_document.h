#pragma once

#include <QObject>
#include <QString>

#include <memory>

class QTextDocument;

namespace hexamill::ui {

struct LineIndexedText;

/// The program being edited: its text (a QTextDocument with its own undo stack), the file it
/// belongs to, and whether it has unsaved changes. Saving is atomic (QSaveFile): a failed
/// save leaves both the file and the buffer as they were and says why.
class ProgramDocument : public QObject
{
    Q_OBJECT

public:
    enum class Change {
        File,     ///< another file (or none) now backs the document
        Modified, ///< the unsaved-changes flag flipped
        Text,     ///< the text changed (by editing or loading)
    };
    Q_ENUM(Change)

    explicit ProgramDocument(QObject *parent = nullptr);
    ~ProgramDocument() override;

    QTextDocument *textDocument() const { return m_text; }
    QString filePath() const { return m_path; }
    /// File name for titles ("untitled.nc" when new).
    QString displayName() const;
    bool isModified() const;
    bool isEmpty() const;

    /// Programs larger than this open read-only in the large-program view, read off the GUI
    /// thread (a QTextDocument of a million lines takes tens of seconds to build) [bytes].
    static constexpr qint64 kEditableBytes = 2ll << 20;
    /// Whether `path` is a file that opens read-only (larger than kEditableBytes).
    static bool opensReadOnly(const QString &path);
    /// The document is a large read-only program (its text may still be being read).
    bool isLarge() const { return m_largePending || m_large != nullptr; }
    /// A large program's text is still being read (see setLargeText()).
    bool isLoading() const { return m_largePending; }
    const std::shared_ptr<const LineIndexedText> &largeText() const { return m_large; }
    /// Makes the document the large program `path`, unmodified, its text to follow.
    void beginLargeLoad(const QString &path);
    /// The text of the large program begun with beginLargeLoad().
    void setLargeText(std::shared_ptr<const LineIndexedText> text);

    /// Reads a file into the document (replacing it, not undoable). Text that is not valid
    /// UTF-8 is read as Latin-1 so nothing is lost; the parser reports the encoding.
    bool load(const QString &path, QString *error);
    /// Writes the document atomically; on success it belongs to `path` and is unmodified.
    bool save(const QString &path, QString *error);
    /// Recovered text (from an autosave): the document belongs to `path` (empty: untitled) and
    /// has unsaved changes; the file on disk is not touched until it is saved.
    void restoreRecovered(const QString &path, const QString &text);
    /// Empty, untitled document.
    void clear();
    /// The text as UTF-8 (what the analysis parses).
    QByteArray utf8() const;

    /// Largest file load() accepts [bytes].
    static constexpr qint64 kMaxFileBytes = 512ll << 20;

signals:
    void changed(hexamill::ui::ProgramDocument::Change change);

private:
    QTextDocument *m_text = nullptr;
    QString m_path;
    std::shared_ptr<const LineIndexedText> m_large; ///< a large program's text (read-only)
    bool m_largePending = false;
};

} // namespace hexamill::ui
