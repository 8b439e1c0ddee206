#pragma once

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/placement.h"

#include <QByteArray>
#include <QFutureWatcher>
#include <QObject>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hexamill::ui {

/// Where a program's text comes from, for the parser to find its subroutine files: the
/// program's file (its folder is searched first; empty: an unsaved text) and the folders of
/// the preferences (PreferencesDialog::subroutinePath()).
struct ProgramSource
{
    std::string fileName;
    std::vector<std::string> subroutinePath;
};

/// Searches the work offset that puts a program on the machine (validate::placeProgram) in
/// the background, like AnalysisController: the text is parsed (with a zero work offset) and
/// the search run off the GUI thread; progress and cancel through the future (the parse
/// reports progress and can stop; the search itself runs to its end), the result by signal
/// in the GUI thread. A new request cancels the one in flight. Never processEvents().
class PlacementController : public QObject
{
    Q_OBJECT

public:
    explicit PlacementController(QObject *parent = nullptr);
    ~PlacementController() override;

    /// Starts a search for the program `text` (UTF-8) from `source` on `machine` with `tools`
    /// (all copied).
    void start(const QByteArray &text, const MachineModel &machine, const gcode::ToolTable &tools,
               const ProgramSource &source = {});
    void cancel();
    bool running() const;
    /// Blocks until the current search (if any) ends - for tests and shutdown.
    void waitForFinished();

    /// The work itself, synchronous. `progress` gets 0..1 and returns false to cancel; then
    /// nullptr is returned.
    static std::shared_ptr<validate::Placement> run(const QByteArray &text,
                                                    const MachineModel &machine,
                                                    const gcode::ToolTable &tools,
                                                    const std::function<bool(double)> &progress,
                                                    const ProgramSource &source = {});

signals:
    void progress(double fraction);
    void finished(std::shared_ptr<const hexamill::validate::Placement> placement);
    void cancelled();

private:
    QFutureWatcher<std::shared_ptr<validate::Placement>> m_watcher;
};

} // namespace hexamill::ui
