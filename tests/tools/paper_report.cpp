// hexamill-paper-report OUT_DIR [PROGRAM]
//
// Simulates the paper's reachable square in the paper's set-up (--paper: the plain
// interpolated profile, no feed-forward) and in HexaMill's default set-up, and writes
//   OUT_DIR/paper-comparison.md          the table of the paper's figures beside both of ours
//   OUT_DIR/images/paper-response-*.png  desired vs actual length per actuator (Figure 11)
//   OUT_DIR/images/paper-error-*.png     length error per actuator (Figure 12)
// Everything in docs/paper-comparison.md comes from this command (scripts/paper-comparison).

#include "hexamill/control/simulation.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"
#include "hexamill/version.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QTextStream>
#include <qcustomplot.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace hexamill;

namespace {

struct Run
{
    QVector<double> t;
    std::array<QVector<double>, 6> desired, actual, error;
    control::Metrics metrics;
    control::Alarm alarm;
};

Run simulate(const std::string &path, bool paper, double followingLimit,
             const MachineModel &m = defaultMachine())
{
    validate::ValidateOptions vo;
    vo.paperMode = paper;
    const auto trajectory
        = validate::validateFile(path, m, validate::parseOptionsFor(m), vo).trajectory;
    control::SimulationOptions so;
    so.paperMode = paper;
    so.followingErrorLimitMm = followingLimit;
    so.holdAtProgramStops = false;
    control::MachineSimulation sim(m, trajectory, so);
    sim.start();
    Run run;
    control::ControlSample s;
    std::uint64_t k = 0;
    while (sim.state() != control::MachineState::Finished
           && sim.state() != control::MachineState::Alarm) {
        sim.step(&s);
        if (k++ % 10 == 0) { // 100 Hz is plenty for a figure
            run.t.push_back(s.time);
            for (int i = 0; i < 6; ++i) {
                run.desired[i].push_back(s.lengthDesired[i]);
                run.actual[i].push_back(s.lengthActual[i]);
                run.error[i].push_back(s.lengthDesired[i] - s.lengthActual[i]);
            }
        }
    }
    run.metrics = sim.metrics();
    run.alarm = sim.alarm();
    return run;
}

void plot(const Run &run, bool error, const QString &title, const QString &file)
{
    QCustomPlot p;
    p.resize(1500, 900);
    p.plotLayout()->clear();
    auto *heading = new QCPTextElement(&p, title, QFont(QStringLiteral("Sans"), 13, QFont::Bold));
    p.plotLayout()->addElement(0, 0, heading);
    auto *grid = new QCPLayoutGrid;
    p.plotLayout()->addElement(1, 0, grid);
    for (int i = 0; i < 6; ++i) {
        auto *rect = new QCPAxisRect(&p);
        grid->addElement(i / 2, i % 2, rect);
        rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("time [s]"));
        rect->axis(QCPAxis::atLeft)
            ->setLabel(error ? QStringLiteral("actuator %1 error [mm]").arg(i + 1)
                             : QStringLiteral("actuator %1 length [mm]").arg(i + 1));
        if (error) {
            QCPGraph *g = p.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            g->setData(run.t, run.error[i], true);
            g->setPen(QPen(QColor(0xc0, 0x30, 0x30), 1.2));
        } else {
            QCPGraph *d = p.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            d->setData(run.t, run.desired[i], true);
            d->setPen(QPen(QColor(0x30, 0x60, 0xc0), 1.6, Qt::DashLine));
            d->setName(QStringLiteral("desired"));
            QCPGraph *a = p.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            a->setData(run.t, run.actual[i], true);
            a->setPen(QPen(QColor(0xd0, 0x70, 0x10), 1.2));
            a->setName(QStringLiteral("actual"));
        }
        rect->axis(QCPAxis::atBottom)->rescale();
        rect->axis(QCPAxis::atLeft)->rescale();
        const QCPRange r = rect->axis(QCPAxis::atLeft)->range();
        const double pad = std::max(1e-6, 0.08 * r.size());
        rect->axis(QCPAxis::atLeft)->setRange(r.lower - pad, r.upper + pad);
    }
    p.replot();
    p.savePng(file, 1500, 900);
}

QString f(double v, int d = 3)
{
    return QString::number(v, 'f', d);
}

MachineModel realisticMachine()
{
    MachineModel m = defaultMachine();
    applyFidelityProfile(m, FidelityProfile::Realistic);
    return m;
}

/// What the realistic profile predicts, and how the paper's figures compare.
void writeRealistic(QTextStream &s, const Run &paperIdeal, const Run &paperReal,
                    const Run &oursReal)
{
    const control::Metrics &r = paperReal.metrics;
    double lo = r.legs[0].meanErrorMm, hi = lo;
    for (const control::ActuatorMetrics &a : r.legs) {
        lo = std::min(lo, a.meanErrorMm);
        hi = std::max(hi, a.meanErrorMm);
    }
    s << "What the realistic profile predicts for the paper's set-up (README, \"Drive "
         "fidelity\": 10-bit potentiometers with noise and filters, friction, backlash, a 3 A "
         "current limit, the platform's weight and a light cut): the legs lag "
      << f(r.overall.meanAbsErrorMm, 2) << " mm on average (RMS " << f(r.overall.rmsErrorMm, 2)
      << " mm, at most " << f(r.overall.maxAbsErrorMm, 2)
      << " mm; ideal drive: " << f(paperIdeal.metrics.overall.meanAbsErrorMm, 2) << " and "
      << f(paperIdeal.metrics.overall.maxAbsErrorMm, 2) << " mm) and the tool tip is off by up to "
      << f(r.maxTipErrorMm, 2)
      << " mm. The lag of a PI without feed-forward dominates; the drive adds its noise on "
         "top. The signed means per actuator ("
      << f(lo, 2) << " … " << f(hi, 2)
      << " mm) stay small because the square's moves are symmetric. The paper's ±0.7–0.9 mm "
         "are two to three times our mean absolute lag and about our largest errors: signed "
         "means that large need a lag that does not cancel over the square, which a PI "
         "without feed-forward gives with gains lower than our tuned ones (the paper does "
         "not publish its gains); a 10-bit sensor's 0.24 mm step is itself a quarter to a "
         "third of those figures, so the measurement cannot resolve much better. With "
         "HexaMill's planner and feed-forward the same realistic machine keeps the tool tip "
         "within "
      << f(oursReal.metrics.maxTipErrorMm, 2) << " mm (RMS " << f(oursReal.metrics.rmsTipErrorMm, 3)
      << " mm), the quantised, noisy sensor first (`hexamill simulate "
         "resources/examples/paper-square-reachable.nc --profile realistic --budget`).\n\n";
}

} // namespace

int main(int argc, char *argv[])
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: hexamill-paper-report OUT_DIR [PROGRAM]\n");
        return 2;
    }
    const QString out = QString::fromLocal8Bit(argv[1]);
    const std::string program
        = argc > 2
              ? argv[2]
              : std::string(HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc");
    QDir().mkpath(out + QStringLiteral("/images"));

    const Run ours = simulate(program, false, -1.0);
    const Run oursReal = simulate(program, false, 0.0, realisticMachine());
    const Run paperReal = simulate(program, true, 0.0, realisticMachine());
    const Run paper = simulate(program, true, 0.0);      // trip off: the whole run
    const Run paperTrip = simulate(program, true, -1.0); // the machine's 1 mm limit
    const std::string ratePath = HEXAMILL_SOURCE_DIR "/resources/examples/rate-limit.nc";
    const Run rateTrip = simulate(ratePath, true, -1.0);
    const Run rateOurs = simulate(ratePath, false, -1.0);

    plot(ours, false, QStringLiteral("HexaMill default set-up: desired vs actual leg length"),
         out + QStringLiteral("/images/paper-response-default.png"));
    plot(paper, false, QStringLiteral("Paper set-up (--paper): desired vs actual leg length"),
         out + QStringLiteral("/images/paper-response-paper.png"));
    plot(ours, true, QStringLiteral("HexaMill default set-up: leg length error"),
         out + QStringLiteral("/images/paper-error-default.png"));
    plot(paper, true, QStringLiteral("Paper set-up (--paper): leg length error"),
         out + QStringLiteral("/images/paper-error-paper.png"));

    QFile md(out + QStringLiteral("/paper-comparison.md"));
    if (!md.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return 1;
    QTextStream s(&md);
    const double paperMeans[6] = {0.8, -0.7, -0.7, 0.9, 0.7, -0.3};
    s << "# The paper's square: its results beside HexaMill's\n\n"
      << "Generated by `scripts/paper-comparison` (tests/tools/paper_report.cpp, HexaMill "
      << kVersion
      << ") from `resources/examples/paper-square-reachable.nc` on the default "
         "machine. Do not edit by hand.\n\n"
      << "* **Paper**: the figures published by Ramadhan, Indrawanto and Nguyen (2023).\n"
      << "* **HexaMill --paper**: the paper's set-up on our model: set points from the plain "
         "interpolated profile at the programmed feed (instant speed changes, no "
         "actuator-aware planning), cascade PI without feed-forward, the same tuned gains.\n"
      << "* **HexaMill default**: feeds planned within every actuator's speed, acceleration "
         "and jerk limits (S-curves, look-ahead), the planned rate and the drive's model "
         "voltage fed forward.\n"
      << "* **HexaMill realistic**: the paper's set-up (`--paper`) on the realistic "
         "drive-fidelity profile, the machine as it would be built (`--profile realistic`).\n\n"
      << "| | Paper | HexaMill --paper | HexaMill default | HexaMill realistic |\n"
         "|---|---:|---:|---:|---:|\n";
    for (int i = 0; i < 6; ++i)
        s << "| actuator " << i + 1 << " mean length error [mm] | " << f(paperMeans[i], 1) << " | "
          << f(paper.metrics.legs[i].meanErrorMm, 3) << " | "
          << f(ours.metrics.legs[i].meanErrorMm, 5) << " | "
          << f(paperReal.metrics.legs[i].meanErrorMm, 3) << " |\n";
    s << "| overall mean length error [mm] | 0.1 | " << f(paper.metrics.overall.meanErrorMm, 3)
      << " | " << f(ours.metrics.overall.meanErrorMm, 5) << " | "
      << f(paperReal.metrics.overall.meanErrorMm, 3) << " |\n"
      << "| mean absolute length error [mm] | – | " << f(paper.metrics.overall.meanAbsErrorMm, 3)
      << " | " << f(ours.metrics.overall.meanAbsErrorMm, 5) << " | "
      << f(paperReal.metrics.overall.meanAbsErrorMm, 3) << " |\n"
      << "| RMS length error [mm] | – | " << f(paper.metrics.overall.rmsErrorMm, 3) << " | "
      << f(ours.metrics.overall.rmsErrorMm, 5) << " | "
      << f(paperReal.metrics.overall.rmsErrorMm, 3) << " |\n"
      << "| max length error [mm] | 26.9 | " << f(paper.metrics.overall.maxAbsErrorMm, 3) << " | "
      << f(ours.metrics.overall.maxAbsErrorMm, 5) << " | "
      << f(paperReal.metrics.overall.maxAbsErrorMm, 3) << " |\n"
      << "| mean rate error [mm/s] | 1.8 | " << f(paper.metrics.overall.meanAbsRateErrorMmPerS, 3)
      << " | " << f(ours.metrics.overall.meanAbsRateErrorMmPerS, 5) << " | "
      << f(paperReal.metrics.overall.meanAbsRateErrorMmPerS, 3) << " |\n"
      << "| max rate error [mm/s] | – | " << f(paper.metrics.overall.maxAbsRateErrorMmPerS, 2)
      << " | " << f(ours.metrics.overall.maxAbsRateErrorMmPerS, 4) << " | "
      << f(paperReal.metrics.overall.maxAbsRateErrorMmPerS, 2) << " |\n"
      << "| max tool-tip error [mm] | – | " << f(paper.metrics.maxTipErrorMm, 3) << " | "
      << f(ours.metrics.maxTipErrorMm, 5) << " | " << f(paperReal.metrics.maxTipErrorMm, 3)
      << " |\n"
      << "| cycle time [s] | – | " << f(paper.metrics.cycleTimeS, 2) << " | "
      << f(ours.metrics.cycleTimeS, 2) << " | " << f(paperReal.metrics.cycleTimeS, 2) << " |\n\n";
    s << "With the machine's following-error limit ("
      << f(defaultMachine().control.followingErrorLimitMm, 1) << " mm) the paper's set-up "
      << (paperTrip.alarm.active ? QStringLiteral("trips on the square: %1.")
                                       .arg(QString::fromStdString(paperTrip.alarm.message))
                                 : QStringLiteral("just follows the square (max error %1 mm).")
                                       .arg(f(paperTrip.metrics.overall.maxAbsErrorMm)))
      << " On `rate-limit.nc`, whose feed is more than the legs can give, it "
      << (rateTrip.alarm.active
              ? QStringLiteral("trips: %1").arg(QString::fromStdString(rateTrip.alarm.message))
              : QStringLiteral("does not trip"))
      << "; the default set-up runs it to the end (max length error "
      << f(rateOurs.metrics.overall.maxAbsErrorMm, 5) << " mm) because the planner slowed "
      << "the moves the legs cannot follow.\n\n"
      << "Why the numbers differ from the paper's: the paper's gains, its rapid feed and its "
         "exact profile are not published, so `--paper` reproduces the set-up, not the "
         "numbers. Its signed means of ±0.7–0.9 mm per actuator are the lag of a PI without "
         "feed-forward at 20 mm/s; ours, with a tuned cascade, lag "
      << f(paper.metrics.overall.meanAbsErrorMm, 2) << " mm on average and up to "
      << f(paper.metrics.overall.maxAbsErrorMm, 2)
      << " mm, and the signed means cancel over the square's symmetric moves. The paper's "
         "26.9 mm transient is the same cause made worse: a profile that asks more of the "
         "drives than they can give.\n\n"
      << "";
    writeRealistic(s, paper, paperReal, oursReal);
    s << "## Figure 11: response per actuator\n\n"
      << "![paper set-up](images/paper-response-paper.png)\n\n"
      << "![default set-up](images/paper-response-default.png)\n\n"
      << "## Figure 12: error per actuator\n\n"
      << "![paper set-up](images/paper-error-paper.png)\n\n"
      << "![default set-up](images/paper-error-default.png)\n";
    s.flush();
    std::printf("wrote %s/paper-comparison.md and 4 figures\n", qPrintable(out));
    return md.error() == QFileDevice::NoError ? 0 : 1;
}
