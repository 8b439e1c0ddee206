#include "ui/program_document.h"

#include "ui/editor/large_program_view.h"

#include <QFile>
#include <QFileInfo>
#include <QPlainTextDocumentLayout>
#include <QSaveFile>
#include <QStringDecoder>
#include <QTextDocument>

namespace hexamill::ui {

ProgramDocument::ProgramDocument(QObject *parent)
    : QObject(parent)
{
    m_text = new QTextDocument(this);
    m_text->setDocumentLayout(new QPlainTextDocumentLayout(m_text));
    m_text->setUndoRedoEnabled(true);
    connect(m_text, &QTextDocument::modificationChanged, this,
            [this] { emit changed(Change::Modified); });
    // Only real edits: a highlighter re-colouring lines emits contentsChanged (and moves the
    // revision) but not contentsChange with characters added or removed.
    connect(m_text, &QTextDocument::contentsChange, this, [this](int, int removed, int added) {
        if (removed != 0 || added != 0)
            emit changed(Change::Text);
    });
}

ProgramDocument::~ProgramDocument() = default;

QString ProgramDocument::displayName() const
{
    return m_path.isEmpty() ? tr("untitled.nc", "file name of a new program; keep the .nc")
                            : QFileInfo(m_path).fileName();
}

bool ProgramDocument::isModified() const
{
    return !isLarge() && m_text->isModified();
}

bool ProgramDocument::isEmpty() const
{
    if (isLarge())
        return m_large ? m_large->bytes.isEmpty() : false;
    return m_text->isEmpty();
}

bool ProgramDocument::opensReadOnly(const QString &path)
{
    return QFileInfo(path).size() > kEditableBytes;
}

void ProgramDocument::beginLargeLoad(const QString &path)
{
    m_large.reset();
    m_largePending = true;
    m_text->setUndoRedoEnabled(false);
    m_text->clear();
    m_text->setUndoRedoEnabled(true);
    m_text->setModified(false);
    m_path = QFileInfo(path).absoluteFilePath();
    emit changed(Change::File);
}

void ProgramDocument::setLargeText(std::shared_ptr<const LineIndexedText> text)
{
    m_large = std::move(text);
    m_largePending = false;
    emit changed(Change::Text);
}

bool ProgramDocument::load(const QString &path, QString *error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = tr("Cannot open %1: %2").arg(path, f.errorString());
        return false;
    }
    if (f.size() > kMaxFileBytes) {
        if (error)
            *error = tr("%1 is %2 MB; HexaMill opens programs up to %3 MB.")
                         .arg(path)
                         .arg(f.size() >> 20)
                         .arg(kMaxFileBytes >> 20);
        return false;
    }
    const QByteArray bytes = f.readAll();
    if (f.error() != QFileDevice::NoError) {
        if (error)
            *error = tr("Reading %1 failed: %2").arg(path, f.errorString());
        return false;
    }
    QStringDecoder utf8(QStringDecoder::Utf8);
    QString text = utf8.decode(bytes);
    if (utf8.hasError())
        text = QString::fromLatin1(bytes);
    m_large.reset();
    m_largePending = false;
    m_text->setUndoRedoEnabled(false);
    m_text->setPlainText(text);
    m_text->setUndoRedoEnabled(true);
    m_text->setModified(false);
    m_path = QFileInfo(path).absoluteFilePath();
    emit changed(Change::File);
    return true;
}

bool ProgramDocument::save(const QString &path, QString *error)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    if (m_largePending) {
        if (error)
            *error = tr("%1 is still being read; save it when it is shown.").arg(displayName());
        return false;
    }
    const QByteArray bytes = utf8();
    if (f.write(bytes) != bytes.size() || !f.commit()) {
        if (error)
            *error = tr("Saving %1 failed: %2. The file on disk is unchanged and your edits "
                        "are still here.")
                         .arg(path, f.errorString());
        f.cancelWriting();
        return false;
    }
    const bool renamed = QFileInfo(path).absoluteFilePath() != m_path;
    m_path = QFileInfo(path).absoluteFilePath();
    m_text->setModified(false);
    if (renamed)
        emit changed(Change::File);
    return true;
}

void ProgramDocument::restoreRecovered(const QString &path, const QString &text)
{
    m_large.reset();
    m_largePending = false;
    m_text->setUndoRedoEnabled(false);
    m_text->setPlainText(text);
    m_text->setUndoRedoEnabled(true);
    m_text->setModified(true);
    m_path = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    emit changed(Change::File);
}

void ProgramDocument::clear()
{
    m_large.reset();
    m_largePending = false;
    m_text->setUndoRedoEnabled(false);
    m_text->clear();
    m_text->setUndoRedoEnabled(true);
    m_text->setModified(false);
    m_path.clear();
    emit changed(Change::File);
}

QByteArray ProgramDocument::utf8() const
{
    if (isLarge())
        return m_large ? m_large->bytes : QByteArray();
    return m_text->toPlainText().toUtf8();
}

} // namespace hexamill::ui
