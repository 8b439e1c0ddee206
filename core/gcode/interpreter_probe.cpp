// Straight probes G38.2 ... G38.5. HexaMill's simulated machine has no probe input, so a probe
// never trips: the move is a straight feed to its target, planned and validated like G1, and
// its line gets a warning that says so. Afterwards #5061 ... #5069 hold the target and #5070 is
// 0, which is what LinuxCNC sets after a probe that did not trip (manual, "G38.n"). LinuxCNC's
// errors (measured with rs274 -g): zero feed, cutter compensation on, G38.2 or G38.4 to where
// the tool already is. In G93 a probe moves at the last units-per-minute feed (rs274 does so).

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

namespace hexamill::gcode {

using namespace interp;

void Interpreter::probe(const Block &b, int motion, std::uint32_t column)
{
    const std::string name = gName(motion);
    if (!(b.words & kAxisWords)) {
        m_sink.error(code::kMissingAxis, b.line, column,
                     name + " needs at least one axis word: the point the probe moves to.");
        return;
    }
    if (m_comp.active()) {
        m_sink.error(code::kModalConflict, b.line, column,
                     name
                         + " cannot probe while cutter radius compensation is on (G41/G42); "
                           "turn it off with G40 first.");
        return;
    }
    const Position end = target(b, false);
    const std::uint8_t present = axisBits(b.words);
    std::uint8_t unknownAfter = m_unknownAxes;
    if (!m_incremental)
        unknownAfter
            = static_cast<std::uint8_t>((unknownAfter & ~present) | (m_unknownOffsets & present));
    const bool known = (m_unknownAxes | unknownAfter) == 0;
    const double feed = m_inverseTime ? m_unitsFeedMmPerMin : m_feedMmPerMin;
    bool ok = true;
    if (!(feed > 0.0) && !m_feedUnknown) {
        m_sink.error(
            code::kMissingFeed, b.line, column,
            name + " cannot probe with a feed rate of 0: give an F word"
                + (m_inverseTime ? " in G94 (in G93 a probe moves at the last G94 feed)." : "."));
        ok = false;
    } else if (known && end == m_position && (motion == 382 || motion == 384)) {
        m_sink.error(code::kProbe, b.line, column,
                     name
                         + " needs a target away from the current point: the probe is already "
                           "there.");
        ok = false;
    }
    m_unknownAxes = unknownAfter;
    // G38.3 and G38.5 to where the tool is: nothing moves, the parameters are set (rs274).
    if (ok && known && feed > 0.0 && end != m_position) {
        Command &c = emit(CommandKind::Motion, b.line, column);
        c.end = end;
        c.value = feed;
        c.motion = MotionKind::Linear;
        c.flags = kProbe;
        m_sink.warning(code::kProbe, b.line, column,
                       name
                           + ": HexaMill's machine has no probe, so the probe never trips: this "
                             "move runs to its target"
                           + (motion == 382 || motion == 384
                                  ? " (on a real machine " + name
                                        + " would then stop the program with an error)."
                                  : std::string("."))
                           + " #5070 reads 0 afterwards.");
    }
    m_position = end;
    if (!ok)
        return;
    // #5061 ... #5069: the target in the program frame; #5070: 0 (not tripped).
    m_probeEnd = programOf(end);
    for (std::size_t k = 0; k < 3; ++k)
        m_probeEnd[k] /= m_unit;
    ++m_probeCount;
}

} // namespace hexamill::gcode
