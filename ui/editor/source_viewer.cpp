#include "ui/editor/source_viewer.h"

#include "ui/editor/program_editor.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QPlainTextDocumentLayout>
#include <QPushButton>
#include <QTextDocument>
#include <QVBoxLayout>

namespace hexamill::ui {

SourceViewer::SourceViewer(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("SourceViewer"));
    m_label = new QLabel(this);
    m_label->setWordWrap(true);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_editor = new ProgramEditor(this);
    m_editor->setReadOnly(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_open = buttons->addButton(QString(), QDialogButtonBox::ActionRole);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_open, &QPushButton::clicked, this, [this] {
        const QString path = m_path;
        emit openRequested(path);
    });
    auto *l = new QVBoxLayout(this);
    l->addWidget(m_label);
    l->addWidget(m_editor, 1);
    l->addWidget(buttons);
    resize(640, 520);
    retranslate();
}

SourceViewer::~SourceViewer() = default;

bool SourceViewer::showFile(const QString &path, int line, int column,
                            const std::vector<Diagnostic> &diagnostics, QString *error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = tr("Cannot read %1: %2").arg(QDir::toNativeSeparators(path), f.errorString());
        return false;
    }
    const QString text = QString::fromUtf8(f.readAll());
    if (path != m_path || !m_document || m_document->toPlainText() != text) {
        auto *doc = new QTextDocument(this);
        doc->setDocumentLayout(new QPlainTextDocumentLayout(doc));
        doc->setPlainText(text);
        m_editor->attachDocument(doc);
        delete m_document;
        m_document = doc;
    }
    m_path = path;
    std::vector<Diagnostic> own;
    const std::string file = path.toStdString();
    for (const Diagnostic &d : diagnostics)
        if (d.file == file)
            own.push_back(d);
    m_editor->setDiagnostics(own);
    retranslate();
    if (line > 0)
        m_editor->goToLine(line, std::max(1, column));
    return true;
}

void SourceViewer::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

void SourceViewer::retranslate()
{
    const QString name = QFileInfo(m_path).fileName();
    setWindowTitle(tr("%1 (read-only)", "window title: a subroutine file shown").arg(name));
    m_label->setText(tr("<b>%1</b> is a subroutine file that the program calls. It is shown "
                        "read-only here; to change it, open it in the editor.",
                        "%1 = the file's path")
                         .arg(QDir::toNativeSeparators(m_path).toHtmlEscaped()));
    m_open->setText(tr("Open in the editor"));
}

} // namespace hexamill::ui
