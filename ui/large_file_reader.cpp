#include "ui/large_file_reader.h"

#include "ui/analysis.h"
#include "ui/editor/large_program_view.h"

#include <QtConcurrent/QtConcurrent>

namespace hexamill::ui {

LargeFileReader::LargeFileReader(QObject *parent)
    : QObject(parent)
{}

LargeFileReader::~LargeFileReader()
{
    cancel();
    for (QFuture<void> &read : m_reads)
        read.waitForFinished();
}

void LargeFileReader::read(const QString &path)
{
    const quint64 serial = ++m_serial;
    m_pending = true;
    m_reads.removeIf([](const QFuture<void> &f) { return f.isFinished(); });
    m_reads.append(QtConcurrent::run([this, serial, path] {
        lowerBackgroundThreadPriority();
        QString error;
        std::shared_ptr<const LineIndexedText> text = LineIndexedText::load(path, &error);
        // Delivered in the GUI thread; the destructor waits for this task, so `this` lives.
        QMetaObject::invokeMethod(
            this,
            [this, serial, path, text, error] {
                if (serial != m_serial)
                    return; // another read started, or cancelled
                m_pending = false;
                emit finished(path, text, error);
            },
            Qt::QueuedConnection);
    }));
}

void LargeFileReader::cancel()
{
    ++m_serial;
    m_pending = false;
}

} // namespace hexamill::ui
