#pragma once

#include "hexamill/control/simulation.h"

#include <string>

namespace hexamill::control {

/// Metrics (and the alarm, if any) as JSON text with stable field names.
std::string metricsToJson(const Metrics &metrics, const Alarm &alarm, bool paperMode,
                          const std::string &file);

/// Where the metrics were measured, for the table's words.
struct MetricsSource
{
    const char *samples = "control samples"; ///< what a sample is ("LinuxCNC polls")
    const char *noVoltage = nullptr;         ///< set: no voltage is known, and this says why
};

/// Metrics as a human-readable table, one actuator per row.
std::string metricsToText(const Metrics &metrics, const Alarm &alarm,
                          const MetricsSource &source = {});

/// Header and row of the per-sample CSV (ARCHITECTURE.md §6 simulate --csv).
std::string csvHeader();
void appendCsvRow(std::string &out, const ControlSample &sample);

} // namespace hexamill::control
