#include "ui/mdi_panel.h"

#include <QEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <utility>

namespace hexamill::ui {

namespace {

const QString kHistoryKey = QStringLiteral("mdi/history");

} // namespace

MdiPanel::MdiPanel(QWidget *parent)
    : QWidget(parent)
    , m_line(new QLineEdit(this))
    , m_send(new QPushButton(this))
    , m_list(new QListWidget(this))
    , m_message(new QLabel(this))
{
    setObjectName(QStringLiteral("MdiPanel"));
    m_line->setObjectName(QStringLiteral("mdiLine"));
    m_line->setClearButtonEnabled(true);
    m_line->installEventFilter(this);
    m_list->setMaximumHeight(110);
    m_list->setObjectName(QStringLiteral("mdiHistory"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *row = new QHBoxLayout;
    row->addWidget(m_line, 1);
    row->addWidget(m_send);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(row);
    layout->addWidget(m_message);
    layout->addWidget(m_list);
    connect(m_line, &QLineEdit::returnPressed, this, &MdiPanel::submit);
    connect(m_send, &QPushButton::clicked, this, &MdiPanel::submit);
    connect(m_list, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        m_line->setText(item->text());
        m_line->setFocus();
    });
    m_history = QSettings().value(kHistoryKey).toStringList();
    for (const QString &h : std::as_const(m_history))
        m_list->addItem(h);
    m_list->scrollToBottom();
    retranslate();
}

void MdiPanel::retranslate()
{
    m_send->setText(tr("Send", "MDI: run the command"));
    m_line->setPlaceholderText(tr("MDI: a G-code line, e.g. G0 X10 Y20", "placeholder"));
    m_line->setToolTip(tr("Manual data input: Enter runs the line from where the machine is, "
                          "after it is validated; Up and Down browse the history."));
}

void MdiPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void MdiPanel::submit()
{
    const QString command = m_line->text().trimmed();
    if (command.isEmpty() || !m_line->isEnabled())
        return;
    emit commandEntered(command);
}

void MdiPanel::accepted(const QString &command)
{
    // The same command twice in a row is kept once (as shells do).
    if (m_history.isEmpty() || m_history.constLast() != command) {
        m_history.append(command);
        m_list->addItem(command);
        while (m_history.size() > kMaxHistory) {
            m_history.removeFirst();
            delete m_list->takeItem(0);
        }
        saveHistory();
    }
    m_list->scrollToBottom();
    m_browse = -1;
    m_line->clear();
    clearMessage();
}

void MdiPanel::refused(const QString &reason, int column)
{
    m_message->setText(column > 0 ? tr("Column %1: %2", "MDI error").arg(column).arg(reason)
                                  : reason);
    m_message->setStyleSheet(QStringLiteral("color:#c03030"));
    // The cursor at the word in error (an error of the whole line, column 1, leaves it at the
    // end, where the operator corrects it).
    if (column > 1)
        m_line->setCursorPosition(column - 1);
    m_line->setFocus();
}

void MdiPanel::clearMessage()
{
    m_message->clear();
    m_message->setStyleSheet({});
}

void MdiPanel::showNote(const QString &text)
{
    m_message->setText(text);
    m_message->setStyleSheet({});
}

QString MdiPanel::message() const
{
    return m_message->text();
}

void MdiPanel::setAvailable(bool available, const QString &reason)
{
    m_line->setEnabled(available);
    m_send->setEnabled(available);
    setToolTip(available ? QString() : reason);
}

void MdiPanel::saveHistory() const
{
    QSettings().setValue(kHistoryKey, m_history);
}

void MdiPanel::browse(int step)
{
    if (m_history.isEmpty())
        return;
    if (m_browse < 0) {
        if (step > 0)
            return;
        m_draft = m_line->text();
        m_browse = int(m_history.size());
    }
    m_browse += step;
    if (m_browse < 0)
        m_browse = 0;
    if (m_browse >= int(m_history.size())) {
        m_browse = -1;
        m_line->setText(m_draft);
        return;
    }
    m_line->setText(m_history[m_browse]);
}

bool MdiPanel::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_line && event->type() == QEvent::KeyPress) {
        const auto *key = static_cast<QKeyEvent *>(event);
        if (key->key() == Qt::Key_Up || key->key() == Qt::Key_Down) {
            browse(key->key() == Qt::Key_Up ? -1 : 1);
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace hexamill::ui
