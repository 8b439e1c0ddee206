#include "ui/autosave.h"

#include "ui/program_document.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTextDocument>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace hexamill::ui {

namespace {

constexpr char kRecoveryFormat[] = "hexamill-recovery";
constexpr int kRecoveryVersion = 1;
constexpr char kRecoverySuffix[] = ".hmrecovery";
/// A recovery file larger than this is not a recovery file of ours [bytes] (UTF-8 and JSON
/// escaping of kMaxChars characters stay below it).
constexpr qint64 kMaxRecoveryBytes = 8 * Autosave::kMaxChars;

QString lockPathOf(const QString &recovery)
{
    return recovery + QStringLiteral(".lock");
}

} // namespace

Autosave::Autosave(ProgramDocument *document, QObject *parent)
    : QObject(parent)
    , m_document(document)
{
    // One file per process: two HexaMills running at once keep their own.
    m_path = QDir(directory())
                 .filePath(QStringLiteral("program-%1-%2%3")
                               .arg(QCoreApplication::applicationPid())
                               .arg(QDateTime::currentMSecsSinceEpoch())
                               .arg(QLatin1String(kRecoverySuffix)));
    m_timer.setInterval(kDefaultIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::saveNow);
    connect(&m_write, &QFutureWatcher<QString>::finished, this, &Autosave::onWriteFinished);
    connect(m_document, &ProgramDocument::changed, this, &Autosave::onDocumentChanged);
    m_timer.start();
}

Autosave::~Autosave()
{
    m_timer.stop();
    waitForIdle();
    removeFile();
}

void Autosave::waitForIdle()
{
    m_write.waitForFinished();
}

QString Autosave::directory()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("recovery"));
}

void Autosave::onDocumentChanged()
{
    if (m_document->isModified()) {
        m_dirty = true;
        return;
    }
    // Saved, reverted, or another file: nothing to recover any more.
    m_dirty = false;
    m_toldTooLarge = false;
    removeFile();
}

void Autosave::saveNow()
{
    if (!m_dirty || !m_document->isModified() || m_write.isRunning())
        return;
    QTextDocument *text = m_document->textDocument();
    if (text->characterCount() > kMaxChars) {
        if (!std::exchange(m_toldTooLarge, true))
            emit tooLarge();
        return;
    }
    startWrite();
}

void Autosave::startWrite()
{
    if (!lock()) {
        emit written(m_path, tr("Cannot lock %1 for the recovery file.").arg(m_path));
        return;
    }
    RecoveryData data{m_document->filePath(), QDateTime::currentDateTime(),
                      m_document->textDocument()->toPlainText()};
    m_dirty = false;
    m_removePending = false;
    const QString path = m_path;
    m_write.setFuture(QtConcurrent::run([path, data = std::move(data)] {
        QString error;
        write(path, data, &error);
        return error;
    }));
}

void Autosave::onWriteFinished()
{
    const QString error = m_write.future().result();
    if (m_removePending || !m_document->isModified())
        removeFile(); // saved while the copy was being written
    else if (!error.isEmpty())
        m_dirty = true; // try again at the next tick
    emit written(m_path, error);
}

void Autosave::removeFile()
{
    if (m_write.isRunning()) {
        m_removePending = true;
        return;
    }
    m_removePending = false;
    QFile::remove(m_path);
    if (m_lock) {
        m_lock->unlock();
        m_lock.reset();
    }
}

bool Autosave::lock()
{
    if (m_lock)
        return true;
    QDir().mkpath(directory());
    auto lock = std::make_unique<QLockFile>(lockPathOf(m_path));
    lock->setStaleLockTime(0); // held as long as the process lives, however long that is
    if (!lock->tryLock(0))
        return false;
    m_lock = std::move(lock);
    return true;
}

QList<OrphanRecovery> Autosave::orphans()
{
    QList<OrphanRecovery> out;
    const QDir dir(directory());
    const QFileInfoList files = dir.entryInfoList(
        {QStringLiteral("*") + QLatin1String(kRecoverySuffix)}, QDir::Files, QDir::Time);
    for (const QFileInfo &f : files) {
        // A live HexaMill holds the lock of its file; QLockFile takes over the lock of a dead
        // process (its PID no longer runs).
        QLockFile lock(lockPathOf(f.absoluteFilePath()));
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            continue;
        lock.unlock();
        out.append({f.absoluteFilePath(), f.lastModified()});
    }
    return out;
}

std::optional<RecoveryData> Autosave::read(const QString &path, QString *error)
{
    const auto fail = [&](const QString &why) -> std::optional<RecoveryData> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return fail(tr("Cannot open the recovery file %1: %2").arg(path, f.errorString()));
    if (f.size() > kMaxRecoveryBytes)
        return fail(tr("The recovery file %1 is too large to be one (%2 MB).")
                        .arg(path)
                        .arg(f.size() >> 20));
    QJsonParseError parse{};
    const QJsonDocument json = QJsonDocument::fromJson(f.readAll(), &parse);
    const QJsonObject o = json.object();
    if (parse.error != QJsonParseError::NoError)
        return fail(tr("The recovery file %1 is damaged (%2 at byte %3); its text cannot be "
                       "recovered.")
                        .arg(path, parse.errorString())
                        .arg(parse.offset));
    if (o.value(QStringLiteral("format")).toString() != QLatin1String(kRecoveryFormat)
        || o.value(QStringLiteral("version")).toInt() != kRecoveryVersion
        || !o.value(QStringLiteral("text")).isString())
        return fail(tr("%1 is not a HexaMill recovery file of this version.").arg(path));
    RecoveryData data;
    data.filePath = o.value(QStringLiteral("file")).toString();
    data.savedAt = QDateTime::fromString(o.value(QStringLiteral("saved")).toString(), Qt::ISODate);
    data.text = o.value(QStringLiteral("text")).toString();
    return data;
}

bool Autosave::write(const QString &path, const RecoveryData &data, QString *error)
{
    QJsonObject o;
    o.insert(QStringLiteral("format"), QLatin1String(kRecoveryFormat));
    o.insert(QStringLiteral("version"), kRecoveryVersion);
    o.insert(QStringLiteral("file"), data.filePath);
    o.insert(QStringLiteral("saved"), data.savedAt.toString(Qt::ISODateWithMs));
    o.insert(QStringLiteral("text"), data.text);
    const QByteArray bytes = QJsonDocument(o).toJson(QJsonDocument::Compact);
    QDir().mkpath(QFileInfo(path).absolutePath());
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (error)
            *error = tr("Cannot write the recovery file %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

void Autosave::discard(const QString &path)
{
    QFile::remove(path);
    QFile::remove(lockPathOf(path));
}

} // namespace hexamill::ui
