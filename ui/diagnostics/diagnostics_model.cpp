#include "ui/diagnostics/diagnostics_model.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStyle>

#include <string_view>
#include <tuple>

namespace hexamill::ui {

DiagnosticsModel::DiagnosticsModel(QObject *parent)
    : QAbstractTableModel(parent)
{}

void DiagnosticsModel::setDiagnostics(std::vector<Diagnostic> diagnostics,
                                      const std::string &mainFile)
{
    beginResetModel();
    m_items = std::move(diagnostics);
    m_mainFile = mainFile;
    m_counts[0] = m_counts[1] = m_counts[2] = 0;
    for (const Diagnostic &d : m_items)
        ++m_counts[int(d.severity)];
    endResetModel();
}

void DiagnosticsModel::appendDiagnostics(const std::vector<Diagnostic> &diagnostics)
{
    if (diagnostics.empty())
        return;
    const int first = int(m_items.size());
    beginInsertRows({}, first, first + int(diagnostics.size()) - 1);
    for (const Diagnostic &d : diagnostics) {
        m_items.push_back(d);
        ++m_counts[int(d.severity)];
    }
    endInsertRows();
}

void DiagnosticsModel::removeCodePrefix(const std::string &prefix)
{
    beginResetModel();
    std::erase_if(m_items, [&prefix](const Diagnostic &d) { return d.code.rfind(prefix, 0) == 0; });
    m_counts[0] = m_counts[1] = m_counts[2] = 0;
    for (const Diagnostic &d : m_items)
        ++m_counts[int(d.severity)];
    endResetModel();
}

namespace {

/// The actuator a validation message names ("... actuator 3 ..."), 0 when none. The messages
/// are core's, in English, and name the actuator this way (validate/validator.cpp).
int actuatorNamedIn(const std::string &message)
{
    static const QRegularExpression actuator(QStringLiteral("\\bactuator (\\d+)"));
    const QRegularExpressionMatch m = actuator.match(QString::fromStdString(message));
    return m.hasMatch() ? m.captured(1).toInt() : 0;
}

bool hasCode(const Diagnostic &d, std::string_view code)
{
    return d.code == code;
}

/// Validation's stable codes (core/validate/codes.h, internal to the core; the CLI and the
/// JSON reports print the same strings).
namespace hintcode {
constexpr std::string_view kStrokeMax = "stroke.max";
constexpr std::string_view kStrokeMin = "stroke.min";
constexpr std::string_view kJointBase = "joint.base";
constexpr std::string_view kJointPlatform = "joint.platform";
constexpr std::string_view kRateStrict = "rate.strict";
constexpr std::string_view kFeedLimited = "feed.limited";
constexpr std::string_view kSingularity = "singularity";
constexpr std::string_view kClearance = "clearance";
} // namespace hintcode

} // namespace

QString DiagnosticsModel::hint(const Diagnostic &d)
{
    namespace codes = hintcode;
    const QString line = QString::number(d.line);
    if (hasCode(d, codes::kStrokeMax) || hasCode(d, codes::kStrokeMin)
        || hasCode(d, codes::kJointBase) || hasCode(d, codes::kJointPlatform))
        return tr("Line %1 is out of reach where the program sits now. Let Program ▸ Place on "
                  "the Machine find a work offset where it fits, or set one with Machine ▸ Work "
                  "Offsets.")
            .arg(line);
    if (hasCode(d, codes::kRateStrict)) {
        const int actuator = actuatorNamedIn(d.message);
        return tr("Line %1 is too fast for actuator %2. Lower the feed F on that line, or turn "
                  "off Program ▸ Strict Rate Check so that the machine slows down there by "
                  "itself.")
            .arg(line)
            .arg(actuator);
    }
    if (hasCode(d, codes::kFeedLimited)) {
        const int actuator = actuatorNamedIn(d.message);
        if (actuator > 0)
            return tr("Line %1 runs slower than programmed: actuator %2 cannot go faster. "
                      "Nothing to fix; lower F there if the time estimate should match the "
                      "program.")
                .arg(line)
                .arg(actuator);
        return tr("Line %1 runs slower than programmed: the machine's speed limits cap it. "
                  "Nothing to fix; lower F there if the time estimate should match the program.")
            .arg(line);
    }
    if (hasCode(d, codes::kSingularity) || hasCode(d, codes::kClearance))
        return tr("At line %1 the platform would come too close to a pose where it goes soft or "
                  "the legs touch. Move the program (Program ▸ Place on the Machine, or a work "
                  "offset) or tilt the tool less (A, B) there.")
            .arg(line);
    if (d.severity == Severity::Error)
        return d.line > 0 ? tr("Correct the G-code at line %1 (double-click the row to go "
                               "there).")
                                .arg(line)
                          : tr("Correct the program file and open it again.");
    return {};
}

void DiagnosticsModel::retranslate()
{
    emit headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
    if (!m_items.empty())
        emit dataChanged(index(0, SeverityColumn), index(rowCount() - 1, SeverityColumn),
                         {Qt::DisplayRole, Qt::ToolTipRole});
}

bool DiagnosticsModel::isOtherFile(const Diagnostic &d) const
{
    return !d.file.empty() && !m_mainFile.empty() && d.file != m_mainFile;
}

int DiagnosticsModel::count(Severity severity) const
{
    return m_counts[int(severity)];
}

int DiagnosticsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_items.size());
}

int DiagnosticsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant DiagnosticsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_items.size()))
        return {};
    const Diagnostic &d = m_items[std::size_t(index.row())];
    switch (role) {
    case SeverityRole:
        return int(d.severity);
    case LineRole:
        return d.line;
    case ColumnRole:
        return d.column;
    case FileRole:
        return isOtherFile(d) ? QString::fromStdString(d.file) : QString();
    case Qt::DecorationRole:
        if (index.column() == SeverityColumn) {
            const QStyle::StandardPixmap icon
                = d.severity == Severity::Error     ? QStyle::SP_MessageBoxCritical
                  : d.severity == Severity::Warning ? QStyle::SP_MessageBoxWarning
                                                    : QStyle::SP_MessageBoxInformation;
            return QApplication::style()->standardIcon(icon);
        }
        return {};
    case Qt::ToolTipRole:
        if (index.column() == LineColumn && isOtherFile(d))
            return tr("Line %1 of %2 (a subroutine file of the program; double-click to see "
                      "it)")
                .arg(d.line)
                .arg(QDir::toNativeSeparators(QString::fromStdString(d.file)));
        if (index.column() == MessageColumn) {
            const QString what = hint(d);
            const QString message = QString::fromStdString(d.message);
            return what.isEmpty() ? message : message + QStringLiteral("\n\n") + what;
        }
        [[fallthrough]];
    case Qt::DisplayRole:
        switch (index.column()) {
        case SeverityColumn:
            return d.severity == Severity::Error     ? tr("error", "diagnostic severity")
                   : d.severity == Severity::Warning ? tr("warning", "diagnostic severity")
                                                     : tr("note", "diagnostic severity");
        case LineColumn:
            if (isOtherFile(d))
                return d.line > 0 ? QStringLiteral("%1:%2")
                                        .arg(QFileInfo(QString::fromStdString(d.file)).fileName())
                                        .arg(d.line)
                                  : QFileInfo(QString::fromStdString(d.file)).fileName();
            return d.line > 0 ? QVariant(d.line) : QVariant(QString());
        case ColumnColumn:
            return d.line > 0 ? QVariant(d.column) : QVariant(QString());
        case CodeColumn:
            return QString::fromStdString(d.code);
        case MessageColumn:
            return QString::fromStdString(d.message);
        default:
            return {};
        }
    default:
        return {};
    }
}

QVariant DiagnosticsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case SeverityColumn:
        return tr("Severity");
    case LineColumn:
        return tr("Line", "table header: program line number");
    case ColumnColumn:
        return tr("Col", "table header, short for column: position in the program line");
    case CodeColumn:
        return tr("Code", "table header: the diagnostic's stable code, e.g. stroke.max");
    case MessageColumn:
        return tr("Message");
    default:
        return {};
    }
}

DiagnosticsFilter::DiagnosticsFilter(QObject *parent)
    : QSortFilterProxyModel(parent)
{}

void DiagnosticsFilter::setSeverityVisible(Severity severity, bool visible)
{
    m_visible[int(severity)] = visible;
    invalidateFilter();
}

void DiagnosticsFilter::setText(const QString &text)
{
    m_text = text;
    invalidateFilter();
}

bool DiagnosticsFilter::filterAcceptsRow(int row, const QModelIndex &parent) const
{
    const QModelIndex i = sourceModel()->index(row, 0, parent);
    const int severity = sourceModel()->data(i, DiagnosticsModel::SeverityRole).toInt();
    if (!m_visible[severity])
        return false;
    if (m_text.isEmpty())
        return true;
    for (int c : {int(DiagnosticsModel::CodeColumn), int(DiagnosticsModel::MessageColumn)})
        if (sourceModel()
                ->index(row, c, parent)
                .data()
                .toString()
                .contains(m_text, Qt::CaseInsensitive))
            return true;
    return false;
}

bool DiagnosticsFilter::lessThan(const QModelIndex &left, const QModelIndex &right) const
{
    switch (left.column()) {
    case DiagnosticsModel::SeverityColumn:
        return left.data(DiagnosticsModel::SeverityRole).toInt()
               < right.data(DiagnosticsModel::SeverityRole).toInt();
    case DiagnosticsModel::LineColumn:
    case DiagnosticsModel::ColumnColumn: {
        // The program's own lines first (no file), then each subroutine file's.
        const auto key = [](const QModelIndex &i) {
            return std::make_tuple(i.data(DiagnosticsModel::FileRole).toString(),
                                   i.data(DiagnosticsModel::LineRole).toUInt(),
                                   i.data(DiagnosticsModel::ColumnRole).toUInt());
        };
        return key(left) < key(right);
    }
    default:
        return QSortFilterProxyModel::lessThan(left, right);
    }
}

} // namespace hexamill::ui
