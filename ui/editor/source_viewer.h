#pragma once

#include "hexamill/common/diagnostic.h"

#include <QDialog>
#include <QString>

#include <vector>

class QLabel;
class QPushButton;
class QTextDocument;

namespace hexamill::ui {

class ProgramEditor;

/// A subroutine file of the program (one that `o<name> call` loaded), shown read-only beside
/// the main window: coloured like the editor, with its own diagnostics underlined and the line
/// asked for in view. Edits happen in the main editor: "Open in the editor" asks for that
/// (the main window first asks about unsaved changes of the program, as for any open).
class SourceViewer : public QDialog
{
    Q_OBJECT

public:
    explicit SourceViewer(QWidget *parent = nullptr);
    ~SourceViewer() override;

    /// Shows `path` (read again from disk when it is another file or changed) at `line`, with
    /// those of `diagnostics` that are in that file; false (with `error`) when unreadable.
    bool showFile(const QString &path, int line, int column,
                  const std::vector<Diagnostic> &diagnostics, QString *error = nullptr);
    const QString &filePath() const { return m_path; }
    ProgramEditor *editor() const { return m_editor; }

signals:
    /// The operator asked to edit the file shown, in the main editor.
    void openRequested(const QString &path);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    QString m_path;
    QLabel *m_label;
    ProgramEditor *m_editor;
    QTextDocument *m_document = nullptr;
    QPushButton *m_open;
};

} // namespace hexamill::ui
