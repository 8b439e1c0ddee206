// Parameters of the language path (ARCHITECTURE.md §4.2): numbered #1 ... #5601 (#1 ... #30
// saved and restored around a call), named locals per call, named globals, and the ones that
// show the interpreter's own state: LinuxCNC's numbered system parameters (homes, offsets,
// tool, position) and its predefined named parameters (#<_x>, #<_metric>, ...).
//
// HexaMill's machine units are mm: the length parameters (#5161 ..., #5211 ..., #5221 ...) hold
// mm, as in a LinuxCNC configuration with LINEAR_UNITS = mm. Writing a work offset parameter
// changes the offset at once (LinuxCNC applies it when the coordinate system is next selected).

#include "gcode/diagnostic_codes.h"
#include "gcode/ngc_runner.h"

#include <cmath>

namespace hexamill::gcode::ngc {

namespace {

/// Axis k of a LinuxCNC 9-axis group (X Y Z A B C U V W) that HexaMill has: 0-5, or -1.
int axisOf(int k)
{
    return k < 6 ? k : -1;
}

} // namespace

Position Runner::programPosition() const
{
    const Interpreter &in = m_interpreter;
    Position p = in.programOf(in.m_position);
    for (std::size_t k = 0; k < 3; ++k)
        p[k] /= in.m_unit;
    return p;
}

bool Runner::systemRead(int index, double &value) const
{
    const Interpreter &in = m_interpreter;
    const auto group = [&](int first, const Position &p) {
        const int axis = axisOf(index - first);
        value = axis < 0 ? 0.0 : p[static_cast<std::size_t>(axis)];
        return true;
    };
    if (index >= 5161 && index <= 5169)
        return group(5161, in.m_home28);
    if (index >= 5181 && index <= 5189)
        return group(5181, in.m_home30);
    if (index == 5600 || index == 5601) {
        // The toolchanger's fault flag and code: no toolchanger here, so 0 (what rs274 reads
        // back even after a write).
        value = 0.0;
        return true;
    }
    if (index == 5210) {
        bool any = false;
        for (double v : in.m_g92)
            any = any || v != 0.0;
        value = any ? 1.0 : 0.0;
        return true;
    }
    if (index >= 5211 && index <= 5219)
        return group(5211, in.m_g92);
    if (index == 5220) {
        value = in.m_coordSystem + 1;
        return true;
    }
    if (index >= 5221 && index <= 5390) {
        const int system = (index - 5221) / 20;
        const int k = (index - 5221) % 20;
        if (k > 9)
            return false;
        if (k == 9) { // #5230, #5250, ...: the XY rotation [deg]
            value = in.m_rotationDeg[static_cast<std::size_t>(system)];
            return true;
        }
        return group(5221 + system * 20, in.m_workOffsets[static_cast<std::size_t>(system)]);
    }
    if (index == 5400) {
        value = in.m_currentTool;
        return true;
    }
    if (index >= 5401 && index <= 5410) {
        // The current tool's entry of the tool table (as G10 L1 left it), not the offset in
        // effect (rs274: G10 L1 of the current tool shows here at once, before any G43).
        const auto it = in.m_tools.find(in.m_currentTool);
        const bool found = it != in.m_tools.end();
        value = !found          ? 0.0
                : index == 5403 ? it->second.lengthMm
                : index == 5410 ? it->second.diameterMm
                                : 0.0;
        return true;
    }
    if (index >= 5420 && index <= 5428) {
        const int axis = axisOf(index - 5420);
        value = axis < 0 ? 0.0 : programPosition()[static_cast<std::size_t>(axis)];
        return true;
    }
    return false;
}

bool Runner::systemWrite(int index, double value, std::uint32_t line, std::uint32_t offset)
{
    Interpreter &in = m_interpreter;
    if ((index >= 5400 && index <= 5413) || (index >= 5420 && index <= 5428)) {
        fail(line, offset, code::kParameter,
             cat("#", std::to_string(index),
                 " is read-only: it shows the tool or the position, which only G-codes "
                 "change."));
        return false;
    }
    const auto group = [&](int first, Position &p) {
        const int axis = axisOf(index - first);
        if (axis >= 0)
            p[static_cast<std::size_t>(axis)] = value;
        return true;
    };
    if (index >= 5161 && index <= 5169)
        return group(5161, in.m_home28);
    if (index >= 5181 && index <= 5189)
        return group(5181, in.m_home30);
    if (index >= 5211 && index <= 5219)
        return group(5211, in.m_g92);
    if (index >= 5221 && index <= 5390) {
        const int system = (index - 5221) / 20;
        const int k = (index - 5221) % 20;
        if (k == 9)
            in.m_rotationDeg[static_cast<std::size_t>(system)] = value;
        else if (k < 9)
            group(5221 + system * 20, in.m_workOffsets[static_cast<std::size_t>(system)]);
    }
    return true;
}

void Runner::syncProbe()
{
    // After a probe (G38.n): #5061 ... #5069 the point it reached (its target: it never trips
    // here), #5070 whether it tripped. Copied once per probe, so a program may write #5070.
    const Interpreter &in = m_interpreter;
    if (in.m_probeCount == m_probesSeen)
        return;
    m_probesSeen = in.m_probeCount;
    for (std::size_t k = 0; k < 9; ++k)
        m_numbered[5061 + k] = k < 6 ? in.m_probeEnd[k] : 0.0;
    m_numbered[5070] = 0.0;
}

bool Runner::numbered(double index, std::uint32_t offset, double &value)
{
    const double rounded = std::nearbyint(index);
    if (std::abs(index - rounded) > 1e-4) {
        fail(m_line, offset, code::kParameter,
             cat("#", formatNumber(index, 6), ": parameter numbers are whole numbers."));
        return false;
    }
    if (rounded < 1 || rounded > 5601) {
        fail(m_line, offset, code::kParameter,
             cat("#", formatNumber(index, 6),
                 " is out of range: numbered parameters are #1 ... #5601."));
        return false;
    }
    const int i = static_cast<int>(rounded);
    if (i >= 5161 && systemRead(i, value))
        return true;
    value = m_numbered[static_cast<std::size_t>(i)];
    return true;
}

bool Runner::predefined(std::string_view name, double &value) const
{
    if (name.empty() || name[0] != '_')
        return false;
    const Interpreter &in = m_interpreter;
    const std::string_view n = name.substr(1);
    static constexpr std::string_view kAxes[] = {"x", "y", "z", "a", "b", "c", "u", "v", "w"};
    for (std::size_t k = 0; k < 9; ++k) {
        if (n == kAxes[k]) {
            value = k < 6 ? programPosition()[k] : 0.0;
            return true;
        }
        if (n.size() == 5 && n.substr(0, 4) == "abs_" && n.substr(4) == kAxes[k] && k < 6) {
            value = in.m_position[k] / (k < 3 ? in.m_unit : 1.0);
            return true;
        }
    }
    struct Entry
    {
        std::string_view name;
        double value;
    };
    const int motion = in.m_motion < 0 ? 800 : in.m_motion;
    const int system = in.m_coordSystem;
    const double plane = in.m_plane == Plane::XY ? 170 : in.m_plane == Plane::ZX ? 180 : 190;
    const Entry entries[] = {
        {"vmajor", 2.9},
        {"vminor", 0},
        {"line", static_cast<double>(m_line)},
        {"motion_mode", static_cast<double>(motion)},
        {"plane", plane},
        {"ccomp", static_cast<double>(in.m_comp.code)},
        {"metric", in.m_inch ? 0.0 : 1.0},
        {"imperial", in.m_inch ? 1.0 : 0.0},
        {"absolute", in.m_incremental ? 0.0 : 1.0},
        {"incremental", in.m_incremental ? 1.0 : 0.0},
        {"inverse_time", in.m_inverseTime ? 1.0 : 0.0},
        {"units_per_minute", in.m_inverseTime ? 0.0 : 1.0},
        {"units_per_rev", 0},
        {"coord_system", system < 6 ? 540.0 + 10 * system : 590.0 + (system - 5)},
        {"tool_offset", in.m_toolLengthMm != 0.0 ? 1.0 : 0.0},
        {"retract_r_plane", 1},
        {"retract_old_z", 0},
        {"spindle_rpm_mode", 1},
        {"spindle_css_mode", 0},
        {"ijk_absolute_mode", in.m_arcAbsolute ? 1.0 : 0.0},
        {"lathe_diameter_mode", 0},
        {"lathe_radius_mode", 1},
        {"spindle_on", in.m_spindle != 5 ? 1.0 : 0.0},
        {"spindle_cw", in.m_spindle == 3 ? 1.0 : 0.0},
        {"mist", 0},
        {"flood", 0},
        {"speed_override", 1},
        {"feed_override", 1},
        {"adaptive_feed", 0},
        {"feed_hold", 1},
        {"feed", in.m_feedWord},
        {"rpm", in.m_spindleRpm},
        {"current_tool", static_cast<double>(in.m_currentTool)},
        {"current_pocket", in.m_currentTool == 0 ? 1.0 : static_cast<double>(in.m_currentTool)},
        {"selected_tool", static_cast<double>(in.m_selectedTool)},
        {"selected_pocket", -1},
        {"value", m_value},
        {"value_returned", m_valueReturned},
        {"task", 0},
        {"call_level", static_cast<double>(m_frames.size() - 1)},
        {"remap_level", 0},
    };
    for (const Entry &e : entries) {
        if (e.name == n) {
            value = e.value;
            return true;
        }
    }
    return false;
}

bool Runner::named(std::uint32_t id, std::uint32_t offset, double &value)
{
    const std::string &name = m_names.name(id);
    const bool global = NameTable::isGlobal(name);
    if (global && predefined(name, value))
        return true;
    const std::vector<double> &values = global ? m_globals : m_frames.back().locals;
    const std::vector<std::uint8_t> &defined = global ? m_globalDefined : m_frames.back().defined;
    if (id < defined.size() && defined[id]) {
        value = values[id];
        return true;
    }
    if (m_readingPast) {
        value = 0.0;
        return true;
    }
    fail(m_line, offset, code::kParameter,
         cat("#<", printableText(name, 80), "> is not defined here",
             global ? std::string(".")
                    : std::string(" (a name without a leading _ is local to its subroutine "
                                  "call; #<_name> is global).")));
    return false;
}

bool Runner::exists(std::uint32_t id)
{
    const std::string &name = m_names.name(id);
    const bool global = NameTable::isGlobal(name);
    double ignored = 0.0;
    if (global && predefined(name, ignored))
        return true;
    const std::vector<std::uint8_t> &defined = global ? m_globalDefined : m_frames.back().defined;
    return id < defined.size() && defined[id];
}

} // namespace hexamill::gcode::ngc
