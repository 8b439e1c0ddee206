#include "ui/help/help_dialog.h"

#include "gcode/code_table.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFile>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSet>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>
#include <tuple>
#include <vector>

namespace hexamill::ui {

namespace {

QString actionLabel(const QAction *a)
{
    QString text = a->text();
    text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
    return text.isEmpty() ? a->toolTip() : text;
}

QString shortcutText(const QAction *a)
{
    QStringList keys;
    for (const QKeySequence &k : a->shortcuts())
        keys << k.toString(QKeySequence::NativeText).toHtmlEscaped();
    return keys.join(QStringLiteral(", "));
}

/// Rows "menu › action | keys" for the actions with shortcuts under `menu`.
void collectMenuShortcuts(const QMenu *menu, const QString &path, QString &rows,
                          QSet<const QAction *> &seen)
{
    for (const QAction *a : menu->actions()) {
        if (a->menu()) {
            collectMenuShortcuts(a->menu(), path + QStringLiteral(" › ") + actionLabel(a), rows,
                                 seen);
            continue;
        }
        if (a->isSeparator() || a->shortcuts().isEmpty() || seen.contains(a))
            continue;
        seen.insert(a);
        rows += QStringLiteral("<tr><td>%1</td><td>%2</td><td><b>%3</b></td></tr>")
                    .arg(path.toHtmlEscaped(), actionLabel(a).toHtmlEscaped(), shortcutText(a));
    }
}

QString codeName(const gcode::CodeInfo &c)
{
    QString name = QStringLiteral("%1%2").arg(QLatin1Char(c.letter)).arg(c.tenths / 10);
    if (c.tenths % 10 != 0)
        name += QStringLiteral(".%1").arg(c.tenths % 10);
    return name;
}

QString cycleText(int tenths)
{
    switch (tenths) {
    case 730:
        return HelpDialog::tr("Drilling cycle with chip breaking");
    case 740:
        return HelpDialog::tr("Left-hand tapping cycle with dwell");
    case 810:
        return HelpDialog::tr("Drilling cycle");
    case 820:
        return HelpDialog::tr("Drilling cycle with dwell");
    case 830:
        return HelpDialog::tr("Peck drilling cycle");
    case 840:
        return HelpDialog::tr("Right-hand tapping cycle with dwell");
    case 850:
        return HelpDialog::tr("Boring cycle, feed out");
    case 860:
        return HelpDialog::tr("Boring cycle, spindle stop, rapid out");
    case 870:
        return HelpDialog::tr("Back boring cycle");
    case 890:
        return HelpDialog::tr("Boring cycle with dwell, feed out");
    default:
        return HelpDialog::tr("Canned cycle");
    }
}

QString motionText(const gcode::CodeInfo &c)
{
    using A = gcode::Action;
    switch (c.action) {
    case A::Rapid:
        return HelpDialog::tr("Rapid move");
    case A::Linear:
        return HelpDialog::tr("Linear move at feed");
    case A::ArcCW:
        return HelpDialog::tr("Arc or helix, clockwise");
    case A::ArcCCW:
        return HelpDialog::tr("Arc or helix, counter-clockwise");
    case A::CancelMotion:
        return HelpDialog::tr("Cancel the canned cycle (no motion mode)");
    case A::CannedCycle:
        return cycleText(c.tenths);
    case A::Spline:
        return HelpDialog::tr("Spline (cubic, quadratic or NURBS)");
    case A::OtherMotion:
        return HelpDialog::tr("Other motion");
    case A::Probe:
        return HelpDialog::tr("Straight probe (the simulated probe never trips)");
    default:
        return {};
    }
}

QString modalText(const gcode::CodeInfo &c)
{
    using A = gcode::Action;
    switch (c.action) {
    case A::Plane:
        return HelpDialog::tr("Select the arc plane (XY, ZX, YZ)");
    case A::OtherPlane:
        return HelpDialog::tr("Select a UV, UW or VW plane (no arcs)");
    case A::Units:
        return c.param ? HelpDialog::tr("Inch units") : HelpDialog::tr("Millimetre units");
    case A::Distance:
        return c.param ? HelpDialog::tr("Incremental distance mode")
                       : HelpDialog::tr("Absolute distance mode");
    case A::ArcDistance:
        return c.param ? HelpDialog::tr("Absolute arc centres (I J K)")
                       : HelpDialog::tr("Incremental arc centres (I J K)");
    case A::InverseTime:
        return HelpDialog::tr("Inverse-time feed mode");
    case A::UnitsPerMinute:
        return HelpDialog::tr("Units-per-minute feed mode");
    case A::FeedPerRev:
        return HelpDialog::tr("Feed per revolution");
    case A::CompensationOff:
        return HelpDialog::tr("Cutter compensation off");
    case A::CompensationOn:
        return HelpDialog::tr("Cutter radius compensation (left or right)");
    case A::ToolLength:
        return HelpDialog::tr("Tool length offset from the tool table");
    case A::ToolLengthGiven:
        return HelpDialog::tr("Tool length offset as written");
    case A::ToolLengthAdd:
        return HelpDialog::tr("Add another tool's length offset");
    case A::ToolLengthCancel:
        return HelpDialog::tr("Cancel the tool length offset");
    case A::CoordSystem:
        return HelpDialog::tr("Select work coordinate system %1").arg(codeName(c));
    case A::PathMode:
        return HelpDialog::tr("Path control mode (exact path, exact stop, blending)");
    case A::RetractMode:
        return c.param ? HelpDialog::tr("Canned cycle return to the R plane")
                       : HelpDialog::tr("Canned cycle return to the start level");
    default:
        return {};
    }
}

QString otherText(const gcode::CodeInfo &c)
{
    using A = gcode::Action;
    switch (c.action) {
    case A::Dwell:
        return HelpDialog::tr("Dwell for P seconds");
    case A::SetCoordSystem:
        return HelpDialog::tr("Set a work offset or tool table entry (L2, L20, …)");
    case A::Home:
        return HelpDialog::tr("Go to a stored position (%1)").arg(codeName(c));
    case A::StoreHome:
        return HelpDialog::tr("Store the current position");
    case A::MachineCoords:
        return HelpDialog::tr("Move in machine coordinates (this line)");
    case A::LocalOffset:
        return HelpDialog::tr("Local coordinate offset");
    case A::AxisOffset:
        return HelpDialog::tr("Coordinate system offset (the current point gets the values)");
    case A::ResetAxisOffset:
        return HelpDialog::tr("Reset the G92 offset");
    case A::SuspendAxisOffset:
        return HelpDialog::tr("Suspend the G92 offset");
    case A::RestoreAxisOffset:
        return HelpDialog::tr("Restore the G92 offset");
    case A::Stop:
        return c.param ? HelpDialog::tr("Optional program stop") : HelpDialog::tr("Program pause");
    case A::End:
        return HelpDialog::tr("Program end");
    case A::Spindle:
        return HelpDialog::tr("Spindle clockwise, counter-clockwise or stop");
    case A::ToolChange:
        return HelpDialog::tr("Tool change");
    case A::SetTool:
        return HelpDialog::tr("Set the tool in the spindle (no change)");
    case A::SaveModal:
        return HelpDialog::tr("Save the modal state");
    case A::InvalidateModal:
        return HelpDialog::tr("Invalidate the saved modal state");
    case A::RestoreModal:
        return HelpDialog::tr("Restore the saved modal state");
    default:
        return {};
    }
}

/// What a code does, from its action in the table (some actions cover a family of codes).
QString codeText(const gcode::CodeInfo &c)
{
    for (QString text : {motionText(c), modalText(c), otherText(c)})
        if (!text.isEmpty())
            return text;
    if (c.letter == 'M' && c.mGroup() == gcode::MGroup::Coolant)
        return HelpDialog::tr("Coolant (no effect on the path)");
    if (c.letter == 'M' && c.mGroup() == gcode::MGroup::Override)
        return HelpDialog::tr("Override switches (no effect on the path)");
    if (c.letter == 'G' && c.tenths == 970)
        return HelpDialog::tr("Spindle speed in RPM");
    return HelpDialog::tr("Accepted");
}

QString groupTitle(const gcode::CodeInfo &c)
{
    if (c.unsupported)
        return HelpDialog::tr("Not supported (an error at the code)");
    if (c.letter == 'M')
        return HelpDialog::tr("M-codes");
    using G = gcode::Group;
    switch (c.gGroup()) {
    case G::NonModal:
        return HelpDialog::tr("Non-modal (group 0)");
    case G::Motion:
        return HelpDialog::tr("Motion and canned cycles (group 1)");
    case G::Plane:
        return HelpDialog::tr("Plane (group 2)");
    case G::Distance:
        return HelpDialog::tr("Distance mode (group 3)");
    case G::ArcDistance:
        return HelpDialog::tr("Arc distance mode (group 4)");
    case G::FeedMode:
        return HelpDialog::tr("Feed mode (group 5)");
    case G::Units:
        return HelpDialog::tr("Units (group 6)");
    case G::CutterComp:
        return HelpDialog::tr("Cutter compensation (group 7)");
    case G::ToolLength:
        return HelpDialog::tr("Tool length offset (group 8)");
    case G::ReturnMode:
        return HelpDialog::tr("Canned cycle return (group 10)");
    case G::CoordSystem:
        return HelpDialog::tr("Coordinate system (group 12)");
    case G::PathMode:
        return HelpDialog::tr("Path control (group 13)");
    case G::SpindleMode:
        return HelpDialog::tr("Spindle speed mode (group 14)");
    case G::Other:
    case G::None:
        break;
    }
    return HelpDialog::tr("Other");
}

} // namespace

HelpDialog::HelpDialog(QMainWindow *window)
    : QDialog(window)
    , m_window(window)
{
    setObjectName(QStringLiteral("HelpDialog"));
    m_tabs = new QTabWidget(this);
    m_guide = new QTextBrowser(this);
    m_shortcuts = new QTextBrowser(this);
    m_codes = new QTextBrowser(this);
    m_guide->setOpenExternalLinks(true);
    m_tabs->addTab(m_guide, QString());
    m_tabs->addTab(m_shortcuts, QString());
    m_tabs->addTab(m_codes, QString());
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_tabs);
    layout->addWidget(buttons);
    resize(760, 560);
    fill();
}

QTextBrowser *HelpDialog::browser(Page page) const
{
    switch (page) {
    case Page::Guide:
        return m_guide;
    case Page::Shortcuts:
        return m_shortcuts;
    case Page::Codes:
        return m_codes;
    }
    return m_guide;
}

void HelpDialog::showPage(Page page)
{
    fill(); // the shortcuts and the language may have changed since
    m_tabs->setCurrentWidget(browser(page));
    show();
    raise();
    activateWindow();
}

void HelpDialog::fill()
{
    setWindowTitle(tr("HexaMill Help"));
    m_tabs->setTabText(0, tr("User Guide"));
    m_tabs->setTabText(1, tr("Keyboard Shortcuts"));
    m_tabs->setTabText(2, tr("Supported G-codes"));
    m_guide->document()->setMarkdown(guideMarkdown());
    m_shortcuts->setHtml(shortcutsHtml(m_window));
    m_codes->setHtml(codesHtml());
}

QString HelpDialog::guideMarkdown()
{
    QFile f(QStringLiteral(":/help/user-guide.md"));
    if (!f.open(QIODevice::ReadOnly))
        return tr("The user guide is missing from this build.");
    return QString::fromUtf8(f.readAll());
}

QString HelpDialog::shortcutsHtml(const QMainWindow *window)
{
    QString rows;
    QSet<const QAction *> seen;
    for (const QAction *top : window->menuBar()->actions())
        if (top->menu())
            collectMenuShortcuts(top->menu(), actionLabel(top), rows, seen);
    // Keys that are not in a menu (jog, overrides): the window's other actions.
    for (const QAction *a : window->findChildren<QAction *>()) {
        if (seen.contains(a) || a->shortcuts().isEmpty() || a->menu())
            continue;
        seen.insert(a);
        rows += QStringLiteral("<tr><td>%1</td><td>%2</td><td><b>%3</b></td></tr>")
                    .arg(tr("Other").toHtmlEscaped(), actionLabel(a).toHtmlEscaped(),
                         shortcutText(a));
    }
    return QStringLiteral("<h2>%1</h2><table cellpadding=\"4\"><tr><th align=\"left\">%2</th>"
                          "<th align=\"left\">%3</th><th align=\"left\">%4</th></tr>%5</table>")
        .arg(tr("Keyboard Shortcuts"), tr("Menu"), tr("Command"), tr("Keys"), rows);
}

QString HelpDialog::codesHtml()
{
    std::vector<const gcode::CodeInfo *> codes;
    for (const gcode::CodeInfo &c : gcode::allCodes())
        codes.push_back(&c);
    // G before M, supported before refused, then by group and number.
    const auto rank = [](const gcode::CodeInfo *c) {
        return std::tuple(c->unsupported != nullptr, c->letter, c->letter == 'G' ? c->group : 0,
                          c->tenths);
    };
    std::stable_sort(codes.begin(), codes.end(),
                     [&](auto *a, auto *b) { return rank(a) < rank(b); });
    QString html = QStringLiteral("<h2>%1</h2><p>%2</p>")
                       .arg(tr("Supported G-codes"),
                            tr("The codes HexaMill's interpreter knows, read from its code table. "
                               "The dialect is LinuxCNC's."));
    QString group;
    for (const gcode::CodeInfo *c : codes) {
        const QString title = groupTitle(*c);
        if (title != group) {
            html += (group.isEmpty() ? QString() : QStringLiteral("</table>"))
                    + QStringLiteral("<h3>%1</h3><table cellpadding=\"3\">")
                          .arg(title.toHtmlEscaped());
            group = title;
        }
        const QString what = c->unsupported ? QString::fromUtf8(c->unsupported) : codeText(*c);
        html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                    .arg(codeName(*c), what.toHtmlEscaped());
    }
    return html + QStringLiteral("</table>");
}

void HelpDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        fill();
    QDialog::changeEvent(event);
}

} // namespace hexamill::ui
