#pragma once

#include "hexamill/control/simulation.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCustomPlot;
class QCPGraph;

namespace hexamill::ui {

/// Live charts of a run (QCustomPlot), as tabs: per actuator desired vs actual length, length
/// error, desired vs actual rate, and the tool-tip error; then the metrics table after a run.
/// Actuators are selectable, with legend, zoom/pan and autoscroll. The whole run is kept (an
/// hour at 1 kHz must not stall the UI: history is stored compactly and decimated for
/// display). Export PNG/CSV.
///
/// Mouse: wheel zooms the time axis, drag pans it; Ctrl+wheel / Ctrl+drag (or wheel / drag on
/// the value axis) zoom and pan the value axis; double-click shows the whole run. Zooming or
/// panning the time axis stops following the newest samples; setFollowing(true) (the "Follow"
/// button) resumes it. Only the visible tab is redrawn, at most 30 times a second while samples
/// stream in, and each graph gets about two points per pixel (min and max of each bucket).
class ChartsPanel : public QWidget
{
    Q_OBJECT

public:
    /// The tabs, in their order.
    enum class Tab {
        Lengths,     ///< desired (dashed) and actual (solid) leg lengths [mm]
        LengthError, ///< desired − actual leg length [mm]
        Rates,       ///< desired (dashed) and actual (solid) leg rates [mm/s]
        TipError,    ///< tool-tip error from forward kinematics [mm]
        Metrics,     ///< the metrics table of the run
    };

    explicit ChartsPanel(QWidget *parent = nullptr);
    ~ChartsPanel() override;

    /// Forgets the run (a new run starts).
    void clear();
    /// Appends samples in time order (GUI thread, called 30-60 times a second while running).
    void appendSamples(const std::vector<control::ControlSample> &samples);
    /// Shows the metrics of a run in the metrics tab (and switches to it when `show`);
    /// `complete` false: the run was ended by Stop or a trip, and its time is not a cycle time.
    void setMetrics(const control::Metrics &metrics, bool show = false, bool complete = true);

    /// Samples held (for tests).
    std::size_t sampleCount() const;
    bool exportPng(const QString &path, int width = 1600, int height = 900);
    bool exportCsv(const QString &path);

    Tab currentTab() const;
    void setCurrentTab(Tab tab);

    /// Whether `actuator` (0-based; the check boxes say 1…6) is drawn, on every tab.
    bool isActuatorVisible(int actuator) const;
    void setActuatorVisible(int actuator, bool visible);

    /// Autoscroll: the time axis shows the last timeWindowS() seconds and follows new samples.
    bool isFollowing() const;
    void setFollowing(bool follow);
    /// Width of the autoscroll window [s] (default 10 s).
    double timeWindowS() const;
    void setTimeWindowS(double seconds);
    /// Shows the whole run (stops following; the value axis fits the data again).
    void fitAll();

    /// The plot of `tab` (nullptr for Metrics), e.g. to inspect its graphs.
    QCustomPlot *plot(Tab tab) const;
    /// The graph of `actuator` (0-based; ignored on TipError) on `tab`; `desired` picks the
    /// dashed set-point graph of Lengths and Rates. nullptr if there is none.
    QCPGraph *graph(Tab tab, int actuator, bool desired = false) const;
    /// Bytes held by the sample history (storage and min/max pyramid).
    std::size_t historyBytes() const;

protected:
    void changeEvent(QEvent *event) override;

private:
    class Private;
    std::unique_ptr<Private> d;
};

} // namespace hexamill::ui
