#pragma once

#include <QDateTime>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <optional>

class QLockFile;

namespace hexamill::ui {

class ProgramDocument;

/// What a recovery file holds: the unsaved text of a program and the file it belongs to.
struct RecoveryData
{
    QString filePath;  ///< the program's file (empty: an untitled program)
    QDateTime savedAt; ///< when the text was autosaved
    QString text;
};

/// A recovery file left by a HexaMill that did not close cleanly (crash, kill -9, power cut).
struct OrphanRecovery
{
    QString path;
    QDateTime modified; ///< the file's time stamp (its contents are read only when offered)
};

/// "Nothing lost" (issue 16, item 11): unsaved edits of the program are written every few
/// seconds to a recovery file of this process in AppDataLocation/recovery, never over the
/// user's file. The file is removed when the document has no unsaved changes (saved,
/// reverted, another file opened) and when the window closes cleanly, so one that is left
/// over belongs to a HexaMill that died; a lock file held by the writing process tells a
/// live instance's file from a dead one's.
///
/// Big programs: files over ProgramDocument::kEditableBytes open read-only and never have
/// unsaved changes, so they are never autosaved. For an edited one, the GUI thread only
/// copies the text when it changed since the last write (QTextDocument::toPlainText, a few ms
/// for the 2 MB an editable program starts at); encoding and writing (QSaveFile: atomic, a
/// crash mid-write keeps the previous recovery file) run on a worker thread, one write at a
/// time. A text over kMaxChars (pasted in) is not autosaved, and the status says so.
class Autosave : public QObject
{
    Q_OBJECT

public:
    /// Largest text autosaved [characters]: 32 times what the editor opens.
    static constexpr qint64 kMaxChars = 64ll << 20;
    /// Default time between autosaves [ms].
    static constexpr int kDefaultIntervalMs = 5000;

    explicit Autosave(ProgramDocument *document, QObject *parent = nullptr);
    /// Waits for a write in flight, then removes this process's recovery file (a clean close).
    ~Autosave() override;

    void setInterval(int ms) { m_timer.setInterval(ms); }
    /// This process's recovery file (it exists only while there are unsaved edits).
    QString recoveryPath() const { return m_path; }
    /// Writes the unsaved text now if it changed since the last write (as the timer does).
    void saveNow();
    /// Blocks until no write is in flight (for a clean close and for tests).
    void waitForIdle();

    /// The folder of the recovery files (AppDataLocation/recovery).
    static QString directory();
    /// Recovery files whose writers are gone, newest first.
    static QList<OrphanRecovery> orphans();
    /// Reads a recovery file; nothing (and `error` says why) when it is unreadable or corrupt.
    static std::optional<RecoveryData> read(const QString &path, QString *error);
    /// Writes a recovery file atomically; false (and `error`) on failure. Thread-safe.
    static bool write(const QString &path, const RecoveryData &data, QString *error);
    /// Deletes a recovery file and its lock.
    static void discard(const QString &path);

signals:
    /// A write finished (`error` empty on success).
    void written(const QString &path, const QString &error);
    /// The text is too large to autosave (emitted once per document).
    void tooLarge();

private:
    void onDocumentChanged();
    void startWrite();
    void onWriteFinished();
    void removeFile();
    bool lock();

    ProgramDocument *m_document;
    QTimer m_timer;
    QString m_path;
    std::unique_ptr<QLockFile> m_lock;
    QFutureWatcher<QString> m_write; ///< the write in flight (its result: the error, or empty)
    bool m_dirty = false;            ///< edits the recovery file does not hold yet
    bool m_removePending = false;    ///< remove the file once the write in flight is done
    bool m_toldTooLarge = false;
};

} // namespace hexamill::ui
