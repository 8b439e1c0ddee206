#pragma once

#include <QFuture>
#include <QList>
#include <QObject>
#include <QString>

#include <memory>

namespace hexamill::ui {

struct LineIndexedText;

/// Reads and indexes large programs (LineIndexedText::load) off the GUI thread for the
/// large-program view: the result by signal in the GUI thread. Only the latest read is
/// delivered: a new read, or cancel(), drops the one in flight (the file is read to its end
/// regardless: the read itself cannot stop). Reads still running are waited for on
/// destruction. Never processEvents().
class LargeFileReader : public QObject
{
    Q_OBJECT

public:
    explicit LargeFileReader(QObject *parent = nullptr);
    ~LargeFileReader() override;

    /// Starts reading `path` (absolute); the read in flight, if any, is dropped.
    void read(const QString &path);
    /// Drops the read in flight: finished() is not emitted for it.
    void cancel();
    /// A read is in flight whose result will be delivered.
    bool running() const { return m_pending; }

signals:
    /// The text of `path`, or null with `error` saying why it could not be read.
    void finished(const QString &path, std::shared_ptr<const hexamill::ui::LineIndexedText> text,
                  const QString &error);

private:
    quint64 m_serial = 0;   ///< the read whose result is delivered (older ones are dropped)
    bool m_pending = false; ///< that read has not finished yet
    QList<QFuture<void>> m_reads;
};

} // namespace hexamill::ui
