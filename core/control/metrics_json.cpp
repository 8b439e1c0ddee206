#include "hexamill/control/metrics_json.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace hexamill::control {

using nlohmann::json;

namespace {

json actuatorJson(const ActuatorMetrics &m)
{
    return json{{"meanErrorMm", m.meanErrorMm},
                {"meanAbsErrorMm", m.meanAbsErrorMm},
                {"rmsErrorMm", m.rmsErrorMm},
                {"maxAbsErrorMm", m.maxAbsErrorMm},
                {"meanRateErrorMmPerS", m.meanRateErrorMmPerS},
                {"meanAbsRateErrorMmPerS", m.meanAbsRateErrorMmPerS},
                {"maxAbsRateErrorMmPerS", m.maxAbsRateErrorMmPerS}};
}

void appendNumber(std::string &out, double v)
{
    char buf[32];
    // Shortest text that reads back to the same double: the CSV loses nothing.
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

} // namespace

std::string metricsToJson(const Metrics &m, const Alarm &alarm, bool paperMode,
                          const std::string &file)
{
    json legs = json::array();
    for (int i = 0; i < 6; ++i) {
        json a = actuatorJson(m.legs[i]);
        a["actuator"] = i + 1;
        legs.push_back(a);
    }
    json root = {{"format", "hexamill-simulation"},
                 {"version", 1},
                 {"file", file},
                 {"mode", paperMode ? "paper" : "default"},
                 {"cycleTimeS", m.cycleTimeS},
                 {"samples", m.samples},
                 {"overall", actuatorJson(m.overall)},
                 {"actuators", legs},
                 {"maxTipErrorMm", m.maxTipErrorMm},
                 {"meanTipErrorMm", m.meanTipErrorMm},
                 {"maxVoltageV", m.maxVoltageV},
                 {"maxFkIterations", m.maxFkIterations},
                 {"tripped", alarm.active}};
    if (alarm.active)
        root["alarm"] = {{"code", alarm.code},
                         {"message", alarm.message},
                         {"line", alarm.line},
                         {"actuator", alarm.actuator + 1},
                         {"timeS", alarm.time}};
    return root.dump(2) + "\n";
}

std::string metricsToText(const Metrics &m, const Alarm &alarm, const MetricsSource &source)
{
    std::string out;
    char buf[256];
    std::snprintf(buf, sizeof buf, "cycle time: %.3f s (%llu %s)\n", m.cycleTimeS,
                  static_cast<unsigned long long>(m.samples), source.samples);
    out += buf;
    out += "actuator  mean err  mean|err|   rms err   max|err|  mean|rate err|  max|rate err|\n";
    out += "              [mm]       [mm]      [mm]       [mm]          [mm/s]         [mm/s]\n";
    auto row = [&](const char *name, const ActuatorMetrics &a) {
        std::snprintf(buf, sizeof buf, "%-8s %9.5f %10.5f %9.5f %10.5f %15.5f %14.5f\n", name,
                      a.meanErrorMm, a.meanAbsErrorMm, a.rmsErrorMm, a.maxAbsErrorMm,
                      a.meanAbsRateErrorMmPerS, a.maxAbsRateErrorMmPerS);
        out += buf;
    };
    for (int i = 0; i < 6; ++i) {
        const std::string name = std::to_string(i + 1);
        row(name.c_str(), m.legs[i]);
    }
    row("all", m.overall);
    std::snprintf(buf, sizeof buf, "tool tip error: max %.5f mm, mean %.5f mm\n", m.maxTipErrorMm,
                  m.meanTipErrorMm);
    out += buf;
    if (source.noVoltage)
        std::snprintf(buf, sizeof buf, "max voltage: n/a (%s)\n", source.noVoltage);
    else
        std::snprintf(buf, sizeof buf, "max voltage: %.3f V\n", m.maxVoltageV);
    out += buf;
    if (alarm.active)
        out += "ALARM (" + alarm.code + "): " + alarm.message + "\n";
    return out;
}

std::string csvHeader()
{
    std::string h = "t_s,tau_s,line,state";
    for (int i = 1; i <= 6; ++i) {
        const std::string n = std::to_string(i);
        h += ",l" + n + "_des_mm,l" + n + "_act_mm,l" + n + "_err_mm,r" + n + "_des_mmps,r" + n
             + "_act_mmps,r" + n + "_err_mmps,v" + n + "_V,i" + n + "_A";
    }
    h += ",tip_err_mm\n";
    return h;
}

void appendCsvRow(std::string &out, const ControlSample &s)
{
    appendNumber(out, s.time);
    out += ',';
    appendNumber(out, s.plannedTime);
    out += ',';
    out += std::to_string(s.line);
    out += ',';
    out += machineStateName(s.state);
    for (int i = 0; i < 6; ++i) {
        const double values[8]
            = {s.lengthDesired[i], s.lengthActual[i], s.lengthDesired[i] - s.lengthActual[i],
               s.rateDesired[i],   s.rateActual[i],   s.rateDesired[i] - s.rateActual[i],
               s.voltage[i],       s.current[i]};
        for (double v : values) {
            out += ',';
            appendNumber(out, v);
        }
    }
    out += ',';
    appendNumber(out, s.tipErrorMm);
    out += '\n';
}

} // namespace hexamill::control
