#pragma once

#include "hexamill/control/simulation.h"

#include <string>

namespace hexamill::control {

/// Metrics (and the alarm, if any) as JSON text with stable field names.
std::string metricsToJson(const Metrics &metrics, const Alarm &alarm, bool paperMode,
                          const std::string &file);

/// Metrics as a human-readable table, one actuator per row.
std::string metricsToText(const Metrics &metrics, const Alarm &alarm);

/// Header and row of the per-sample CSV (ARCHITECTURE.md §6 simulate --csv).
std::string csvHeader();
void appendCsvRow(std::string &out, const ControlSample &sample);

} // namespace hexamill::control
