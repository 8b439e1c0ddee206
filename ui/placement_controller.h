#pragma once

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/placement.h"
#include "ui/analysis.h"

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

/// A placement as the operator is asked about it: the search's offset, and the program
/// validated there exactly as the analysis will validate it after Yes (from where the machine
/// stands, all pieces, exact bounds). The margin the question names is the validation's, so
/// Place and the validation panel report one margin by one definition (issue 16 item 7: Place
/// said 112.59 mm from its sampled poses, the validation then 10.17 mm).
struct PlacementProposal
{
    validate::Placement placement;
    bool checked = false; ///< validated at the offset (only when the search found one)
    bool valid = false;   ///< that validation's verdict
    std::size_t errors = 0;
    double strokeMarginMm = 0.0; ///< its smallest stroke margin
    int strokeLeg = 0;           ///< 0-based
    std::uint32_t strokeLine = 0;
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

    /// Starts a search for the program `text` (UTF-8) from `source` on `check`'s machine with
    /// its tools, then validates it at the offset found as `check` says (its G54 replaced by
    /// the offset; all copied).
    void start(const QByteArray &text, const AnalysisInput &check,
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
    /// The search (run()), then the validation at its offset; nullptr when cancelled.
    static std::shared_ptr<PlacementProposal> propose(const QByteArray &text,
                                                      const AnalysisInput &check,
                                                      const std::function<bool(double)> &progress,
                                                      const ProgramSource &source = {});

signals:
    void progress(double fraction);
    void finished(std::shared_ptr<const hexamill::ui::PlacementProposal> proposal);
    void cancelled();

private:
    QFutureWatcher<std::shared_ptr<PlacementProposal>> m_watcher;
};

} // namespace hexamill::ui
