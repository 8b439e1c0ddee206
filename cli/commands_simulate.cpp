#include "cli/args.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "hexamill/control/budget.h"
#include "hexamill/control/metrics_json.h"
#include "hexamill/control/simulation.h"
#include "hexamill/validate/validator.h"

#include <cstdio>
#include <fstream>
#include <ostream>

namespace hexamill::cli {

ExitCode runSimulate(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err)
{
    std::string error;
    const auto args = parseArgs(tokens,
                                {{"--machine", 1, 1},
                                 {"--work-offset", 3, 6},
                                 {"--subroutine-path", 1, 1},
                                 {"--csv", 1, 1},
                                 {"--json", 0, 0},
                                 {"--paper", 0, 0},
                                 {"--following-error", 1, 1},
                                 {"--profile", 1, 1},
                                 {"--budget", 0, 0}},
                                error);
    if (!args) {
        err << "hexamill simulate: " << error << '\n';
        return ExitCode::Usage;
    }
    if (args->positional.size() != 1) {
        err << "hexamill simulate: expected one FILE (see hexamill --help)\n";
        return ExitCode::Usage;
    }
    const std::string file = args->positional.front();
    gcode::Position workOffset;
    if (!workOffsetFromArgs(*args, workOffset, "simulate", err))
        return ExitCode::Usage;
    auto machine = machineFromArgs(*args, err);
    if (!machine)
        return ExitCode::Usage;
    if (const auto *p = args->values("--profile")) {
        FidelityProfile profile;
        if (!parseFidelityProfile(p->front(), profile)) {
            err << "hexamill simulate: --profile must be ideal or realistic\n";
            return ExitCode::Usage;
        }
        applyFidelityProfile(*machine, profile);
    }
    if (args->has("--budget") && args->has("--csv")) {
        err << "hexamill simulate: --budget runs many simulations; it takes no --csv\n";
        return ExitCode::Usage;
    }
    control::SimulationOptions so;
    so.paperMode = args->has("--paper");
    so.holdAtProgramStops = false;
    if (const auto *fe = args->values("--following-error")) {
        double v;
        if (!parseNumbers(*fe, &v, 1, "simulate", "--following-error MM", err) || v < 0.0) {
            err << "hexamill simulate: --following-error needs a number ≥ 0 (0 = off)\n";
            return ExitCode::Usage;
        }
        so.followingErrorLimitMm = v;
    }
    {
        std::ifstream probe(file, std::ios::binary);
        if (!probe) {
            err << "hexamill simulate: cannot read " << file << '\n';
            return ExitCode::Usage;
        }
    }

    validate::ValidateOptions vo;
    vo.paperMode = so.paperMode;
    gcode::ParseOptions po = validate::parseOptionsFor(*machine, workOffset);
    if (const auto *sp = args->values("--subroutine-path"))
        po.subroutinePath = splitSearchPath(sp->front());
    po.fileName = file;
    const validate::Validation validation = validate::validateFile(file, *machine, po, vo);
    const validate::Report &report = validation.report;
    if (!report.valid() || !validation.trajectory) {
        for (const Diagnostic &d : report.diagnostics)
            if (d.severity == Severity::Error)
                err << formatDiagnostic(d) << '\n';
        err << "hexamill simulate: " << file
            << " is not valid on this machine; nothing was simulated\n";
        return ExitCode::Failure;
    }

    if (args->has("--budget")) {
        // Every run to its end, so that each effect's figures cover the whole program.
        if (!args->has("--following-error"))
            so.followingErrorLimitMm = 0.0;
        const control::AccuracyBudget budget
            = control::accuracyBudget(*machine, validation.trajectory, so);
        out << (args->has("--json") ? control::budgetToJson(budget, file, machine->profile)
                                    : control::budgetToText(budget, file, machine->profile));
        return budget.rows[1].tripped ? ExitCode::Failure : ExitCode::Ok;
    }

    std::FILE *csv = nullptr;
    if (const auto *c = args->values("--csv")) {
        csv = std::fopen(c->front().c_str(), "wb");
        if (!csv) {
            err << "hexamill simulate: cannot write " << c->front() << '\n';
            return ExitCode::Usage;
        }
    }
    control::MachineSimulation sim(*machine, validation.trajectory, so);
    sim.start();
    control::ControlSample sample;
    std::string buffer;
    if (csv)
        buffer = control::csvHeader();
    bool writeFailed = false;
    while (sim.state() != control::MachineState::Finished
           && sim.state() != control::MachineState::Alarm) {
        sim.step(csv ? &sample : nullptr);
        if (csv) {
            control::appendCsvRow(buffer, sample);
            if (buffer.size() > (1u << 20)) {
                writeFailed = writeFailed
                              || std::fwrite(buffer.data(), 1, buffer.size(), csv) != buffer.size();
                buffer.clear();
            }
        }
    }
    if (csv) {
        writeFailed
            = writeFailed || std::fwrite(buffer.data(), 1, buffer.size(), csv) != buffer.size();
        writeFailed = std::fclose(csv) != 0 || writeFailed;
        if (writeFailed) {
            err << "hexamill simulate: writing " << args->values("--csv")->front() << " failed\n";
            return ExitCode::Usage;
        }
    }
    const control::Metrics m = sim.metrics();
    if (args->has("--json"))
        out << control::metricsToJson(m, sim.alarm(), so.paperMode, file);
    else
        out << control::metricsToText(m, sim.alarm());
    if (sim.alarm().active) {
        err << file << ":" << sim.alarm().line << ":1: error: trip." << sim.alarm().code << ": "
            << sim.alarm().message << '\n';
        return ExitCode::Failure;
    }
    return ExitCode::Ok;
}

} // namespace hexamill::cli
