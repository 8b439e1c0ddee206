#include "ui/editor/large_program_view.h"

#include "ui/editor/line_diagnostics.h"

#include <QFile>
#include <QFontDatabase>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QToolTip>

#include <algorithm>

namespace hexamill::ui {

QString LineIndexedText::line(int index) const
{
    if (index < 0 || index >= lineCount())
        return {};
    std::uint32_t b = starts[std::size_t(index)];
    std::uint32_t e = starts[std::size_t(index) + 1];
    // Strip the line end (LF, CR LF or CR).
    while (e > b && (bytes[qsizetype(e) - 1] == '\n' || bytes[qsizetype(e) - 1] == '\r'))
        --e;
    return QString::fromUtf8(bytes.constData() + b, qsizetype(e - b));
}

std::shared_ptr<const LineIndexedText> LineIndexedText::fromBytes(QByteArray bytes)
{
    auto t = std::make_shared<LineIndexedText>();
    const char *data = bytes.constData();
    const std::size_t n = std::size_t(bytes.size());
    // About 30 bytes per line in CAM output: one reservation, rarely a second.
    t->starts.reserve(n / 24 + 2);
    t->starts.push_back(0);
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const char c = data[i];
        if (c != '\n' && c != '\r')
            continue;
        t->longestLine
            = std::max(t->longestLine, int(std::min<std::size_t>(i - lineStart, 1 << 20)));
        if (c == '\r' && i + 1 < n && data[i + 1] == '\n')
            ++i;
        lineStart = i + 1;
        t->starts.push_back(std::uint32_t(lineStart));
    }
    t->longestLine = std::max(t->longestLine, int(std::min<std::size_t>(n - lineStart, 1 << 20)));
    // Every start begins a line (after a final line end: an empty last line, as in the
    // editor); the last line ends at the end.
    t->starts.push_back(std::uint32_t(n));
    t->bytes = std::move(bytes);
    return t;
}

std::shared_ptr<const LineIndexedText> LineIndexedText::load(const QString &path, QString *error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = LargeProgramView::tr("Cannot open %1: %2").arg(path, f.errorString());
        return nullptr;
    }
    // Line starts are 32-bit offsets.
    if (f.size() >= (qint64(1) << 32)) {
        if (error)
            *error = LargeProgramView::tr("%1 is too large to show.").arg(path);
        return nullptr;
    }
    QByteArray bytes = f.readAll();
    if (f.error() != QFileDevice::NoError) {
        if (error)
            *error = LargeProgramView::tr("Reading %1 failed: %2").arg(path, f.errorString());
        return nullptr;
    }
    return fromBytes(std::move(bytes));
}

LargeProgramView::LargeProgramView(QWidget *parent)
    : QAbstractScrollArea(parent)
{
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setFocusPolicy(Qt::StrongFocus);
    viewport()->setAutoFillBackground(false);
    viewport()->setCursor(Qt::IBeamCursor);
    verticalScrollBar()->setSingleStep(1);
    connect(verticalScrollBar(), &QScrollBar::valueChanged, viewport(),
            qOverload<>(&QWidget::update));
    connect(horizontalScrollBar(), &QScrollBar::valueChanged, viewport(),
            qOverload<>(&QWidget::update));
}

LargeProgramView::~LargeProgramView() = default;

void LargeProgramView::setText(std::shared_ptr<const LineIndexedText> text)
{
    m_text = std::move(text);
    m_diagnostics.clear();
    m_executingLine = 0;
    m_currentLine = 1;
    verticalScrollBar()->setValue(0);
    horizontalScrollBar()->setValue(0);
    updateScrollBars();
    viewport()->update();
}

void LargeProgramView::setDiagnostics(const std::vector<Diagnostic> &diagnostics)
{
    m_diagnostics = diagnostics;
    std::stable_sort(m_diagnostics.begin(), m_diagnostics.end(),
                     [](const Diagnostic &a, const Diagnostic &b) { return a.line < b.line; });
    viewport()->update();
}

void LargeProgramView::setExecutingLine(int line)
{
    if (line == m_executingLine)
        return;
    m_executingLine = line;
    if (line > 0 && m_follow) {
        const int first = firstVisibleLine();
        const int rows = visibleLines();
        if (line < first || line >= first + rows - 2)
            verticalScrollBar()->setValue(std::max(0, line - 1 - rows / 3));
    }
    viewport()->update();
}

void LargeProgramView::goToLine(int line, int /*column*/)
{
    if (!m_text)
        return;
    setCurrentLine(line, false);
    ensureVisible(m_currentLine, true);
    setFocus(Qt::OtherFocusReason);
}

int LargeProgramView::firstVisibleLine() const
{
    return verticalScrollBar()->value() + 1;
}

int LargeProgramView::lineHeight() const
{
    return std::max(1, fontMetrics().height());
}

int LargeProgramView::gutterWidth() const
{
    int digits = 1;
    for (int n = std::max(1, lineCount()); n >= 10; n /= 10)
        ++digits;
    return 16 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * std::max(digits, 3);
}

int LargeProgramView::visibleLines() const
{
    return std::max(1, viewport()->height() / lineHeight());
}

void LargeProgramView::updateScrollBars()
{
    const int rows = visibleLines();
    verticalScrollBar()->setRange(0, std::max(0, lineCount() - rows + 1));
    verticalScrollBar()->setPageStep(rows);
    const int charWidth = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    const int textWidth = m_text ? m_text->longestLine * charWidth + 2 * charWidth : 0;
    const int room = std::max(1, viewport()->width() - gutterWidth());
    horizontalScrollBar()->setRange(0, std::max(0, textWidth - room));
    horizontalScrollBar()->setPageStep(room);
    horizontalScrollBar()->setSingleStep(charWidth);
}

void LargeProgramView::setCurrentLine(int line, bool visible)
{
    if (!m_text)
        return;
    line = std::clamp(line, 1, std::max(1, lineCount()));
    if (visible)
        ensureVisible(line, false);
    if (line != m_currentLine) {
        m_currentLine = line;
        emit cursorLineChanged(line);
    }
    viewport()->update();
}

void LargeProgramView::ensureVisible(int line, bool centre)
{
    const int rows = visibleLines();
    const int first = firstVisibleLine();
    if (centre)
        verticalScrollBar()->setValue(std::max(0, line - 1 - rows / 2));
    else if (line < first)
        verticalScrollBar()->setValue(line - 1);
    else if (line > first + rows - 1)
        verticalScrollBar()->setValue(line - rows);
}

void LargeProgramView::paintEvent(QPaintEvent *event)
{
    QPainter p(viewport());
    const QPalette &pal = palette();
    p.fillRect(event->rect(), pal.color(QPalette::Base));
    const int gutter = gutterWidth();
    p.fillRect(QRect(0, 0, gutter, viewport()->height()), pal.color(QPalette::AlternateBase));
    if (!m_text)
        return;
    const QFontMetrics fm = fontMetrics();
    const int h = lineHeight();
    const int first = verticalScrollBar()->value();
    const int rows = viewport()->height() / h + 2;
    const int x0 = gutter + 4 - horizontalScrollBar()->value();
    const int width = viewport()->width();
    for (int r = 0; r < rows; ++r) {
        const int index = first + r;
        if (index >= m_text->lineCount())
            break;
        const int line = index + 1;
        const int y = r * h;
        if (line == m_currentLine)
            p.fillRect(QRect(gutter, y, width - gutter, h), pal.color(QPalette::AlternateBase));
        if (line == m_executingLine) {
            p.fillRect(QRect(gutter, y, width - gutter, h), QColor(0x3d, 0x8b, 0xfd, 70));
            p.fillRect(QRect(0, y, gutter, h), QColor(0x3d, 0x8b, 0xfd, 90));
        }
        const QString text = m_text->line(index);
        p.setClipRect(QRect(gutter, 0, width - gutter, viewport()->height()));
        p.setPen(pal.color(QPalette::Text));
        p.drawText(x0, y + fm.ascent(), text);
        const std::span<const Diagnostic> onLine = diagnosticsOnLine(m_diagnostics, line);
        const int worst = worstSeverityOnLine(m_diagnostics, line);
        if (worst >= int(Severity::Warning)) {
            // A wavy underline from the first diagnostic's column to the end of the line.
            const int col = std::clamp(int(onLine.front().column) - 1, 0, int(text.size()));
            const int xa = x0 + fm.horizontalAdvance(text.left(col));
            const int xb = std::max(xa + fm.horizontalAdvance(QLatin1Char('M')),
                                    x0 + fm.horizontalAdvance(text));
            QPainterPath wave;
            const double base = y + fm.ascent() + 2.5;
            wave.moveTo(xa, base);
            for (int x = xa, k = 0; x < xb; x += 2, ++k)
                wave.lineTo(x + 2, base + ((k & 1) ? 0.0 : 1.5));
            p.setPen(QPen(severityColor(worst), 1.0));
            p.drawPath(wave);
        }
        p.setClipping(false);
        if (worst >= 0) {
            p.setBrush(severityColor(worst));
            p.setPen(Qt::NoPen);
            p.drawEllipse(QPointF(6, y + h / 2.0), 3.5, 3.5);
        }
        p.setPen(line == m_currentLine ? pal.color(QPalette::Text)
                                       : pal.color(QPalette::PlaceholderText));
        p.drawText(0, y, gutter - 4, h, Qt::AlignRight | Qt::AlignVCenter, QString::number(line));
    }
}

void LargeProgramView::resizeEvent(QResizeEvent *event)
{
    QAbstractScrollArea::resizeEvent(event);
    updateScrollBars();
}

void LargeProgramView::mousePressEvent(QMouseEvent *event)
{
    if (!m_text || event->button() != Qt::LeftButton) {
        QAbstractScrollArea::mousePressEvent(event);
        return;
    }
    const int line = firstVisibleLine() + int(event->position().y()) / lineHeight();
    if (line <= lineCount())
        setCurrentLine(line, true);
    setFocus(Qt::MouseFocusReason);
}

void LargeProgramView::keyPressEvent(QKeyEvent *event)
{
    if (!m_text) {
        QAbstractScrollArea::keyPressEvent(event);
        return;
    }
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    const int page = std::max(1, visibleLines() - 1);
    switch (event->key()) {
    case Qt::Key_Up:
        setCurrentLine(m_currentLine - 1, true);
        break;
    case Qt::Key_Down:
        setCurrentLine(m_currentLine + 1, true);
        break;
    case Qt::Key_PageUp:
        verticalScrollBar()->setValue(verticalScrollBar()->value() - page);
        setCurrentLine(m_currentLine - page, true);
        break;
    case Qt::Key_PageDown:
        verticalScrollBar()->setValue(verticalScrollBar()->value() + page);
        setCurrentLine(m_currentLine + page, true);
        break;
    case Qt::Key_Home:
        if (ctrl)
            setCurrentLine(1, true);
        else
            horizontalScrollBar()->setValue(0);
        break;
    case Qt::Key_End:
        if (ctrl)
            setCurrentLine(lineCount(), true);
        else
            horizontalScrollBar()->setValue(horizontalScrollBar()->maximum());
        break;
    case Qt::Key_Left:
        horizontalScrollBar()->triggerAction(QAbstractSlider::SliderSingleStepSub);
        break;
    case Qt::Key_Right:
        horizontalScrollBar()->triggerAction(QAbstractSlider::SliderSingleStepAdd);
        break;
    default:
        QAbstractScrollArea::keyPressEvent(event);
        return;
    }
    event->accept();
}

bool LargeProgramView::viewportEvent(QEvent *event)
{
    if (event->type() == QEvent::ToolTip && m_text) {
        auto *help = static_cast<QHelpEvent *>(event);
        const int line = firstVisibleLine() + help->pos().y() / lineHeight();
        QStringList messages;
        const std::span<const Diagnostic> onLine = diagnosticsOnLine(m_diagnostics, line);
        for (const Diagnostic &d : onLine.first(std::min<std::size_t>(8, onLine.size())))
            messages << QString::fromStdString(d.code + ": " + d.message);
        if (messages.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), messages.join(QLatin1Char('\n')), viewport());
        return true;
    }
    return QAbstractScrollArea::viewportEvent(event);
}

} // namespace hexamill::ui
