#pragma once

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/placement.h"

#include <QByteArray>
#include <QFutureWatcher>
#include <QObject>

#include <functional>
#include <memory>

namespace hexamill::ui {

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

    /// Starts a search for the program `text` (UTF-8) on `machine` with `tools` (all copied).
    void start(const QByteArray &text, const MachineModel &machine, const gcode::ToolTable &tools);
    void cancel();
    bool running() const;
    /// Blocks until the current search (if any) ends - for tests and shutdown.
    void waitForFinished();

    /// The work itself, synchronous. `progress` gets 0..1 and returns false to cancel; then
    /// nullptr is returned.
    static std::shared_ptr<validate::Placement> run(const QByteArray &text,
                                                    const MachineModel &machine,
                                                    const gcode::ToolTable &tools,
                                                    const std::function<bool(double)> &progress);

signals:
    void progress(double fraction);
    void finished(std::shared_ptr<const hexamill::validate::Placement> placement);
    void cancelled();

private:
    QFutureWatcher<std::shared_ptr<validate::Placement>> m_watcher;
};

} // namespace hexamill::ui
