// The decoder: a line's G and M codes sorted into their modal groups by the code table
// (code_table.cpp), with the conflicts between them.

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

namespace hexamill::gcode {

using namespace interp;

void Interpreter::decode(const Block &b, Decoded &d)
{
    for (std::size_t i = 0; i < b.gCount; ++i)
        decodeG(b, i, d);
    for (std::size_t i = 0; i < b.mCount; ++i)
        decodeM(b, i, d);
    // A code that takes the axis words for itself and a motion on one line fight over them.
    const Slot &motion = d.g(Group::Motion);
    if (motion.code >= 0 && motion.action() != Action::CancelMotion && d.axesOwned()) {
        const Slot &nonModal = d.g(Group::NonModal);
        const int owner = nonModal.code >= 0 && nonModal.action() != Action::MachineCoords
                              ? nonModal.code
                              : d.g(Group::ToolLength).code;
        m_sink.error(code::kModalConflict, b.line, b.column(motion.offset),
                     cat(gName(owner), " and ", gName(motion.code))
                         + " both use the axis words; put them on separate lines.");
        d.bad = true;
    }
}

void Interpreter::decodeG(const Block &b, std::size_t i, Decoded &d)
{
    const int t = b.g[i];
    const std::uint32_t off = b.gOffset[i];
    const CodeInfo *info = findCode('G', t);
    if (!info) {
        m_sink.error(code::kUnknownCode, b.line, b.column(off), gName(t) + " is not a G-code.");
        d.bad = true;
        return;
    }
    if (info->unsupported) {
        m_sink.error(code::kUnsupported, b.line, b.column(off),
                     cat("unsupported: ", info->unsupported, " (", gName(t), ")"));
        d.bad = true; // still takes its group: a second code of the group is a conflict too
    }
    Slot &slot = d.g(info->gGroup());
    if (slot.code >= 0 && info->gGroup() == Group::Motion && slot.code != t
        && (t == 800 || slot.code == 800)) {
        // G80 beside another motion code: the other one wins (LinuxCNC reads the safe-start
        // line "G00 G17 G21 G40 G49 G80 G90" that post-processors write that way).
        if (t != 800)
            slot = {t, off, info};
        return;
    }
    if (slot.code >= 0) {
        m_sink.error(code::kModalConflict, b.line, b.column(off),
                     slot.code == t ? gName(t) + " appears twice on this line."
                                    : cat(gName(slot.code), " and ", gName(t))
                                          + " belong to the same modal group; only one of them "
                                            "is allowed on a line.");
        d.bad = true;
        return;
    }
    slot = {t, off, info};
}

void Interpreter::decodeM(const Block &b, std::size_t i, Decoded &d)
{
    const int t = b.m[i];
    const std::uint32_t off = b.mOffset[i];
    const std::string name = t % 10 ? cat("M", std::to_string(t / 10), ".", std::to_string(t % 10))
                                    : cat("M", std::to_string(t / 10));
    const CodeInfo *info = findCode('M', t);
    if (info && info->unsupported) {
        m_sink.error(code::kUnsupported, b.line, b.column(off),
                     std::string("unsupported: ") + info->unsupported + " (" + name + ")");
        d.bad = true;
        return;
    }
    if (!info && !((t >= 620 && t <= 680) || (t >= 1000 && t <= 1990))) {
        // LinuxCNC refuses every other M-code it does not know.
        m_sink.error(code::kUnknownCode, b.line, b.column(off),
                     t >= 2000 ? cat(name, " is not an M-code: M-codes go up to M199.")
                               : cat(name, " is not an M-code."));
        d.bad = true;
        return;
    }
    if (!info) {
        // M62-M68 (I/O) and the user M-codes M100-M199 take P, Q, E or L words.
        d.ignoredWithWords = true;
        m_sink.warning(
            code::kIgnored, b.line, b.column(off),
            name + " is not an M-code HexaMill knows"
                + (t >= 1000 && t < 2000 ? std::string(" (a user M-code)") : std::string())
                + "; it was ignored.");
        return;
    }
    Slot &slot = d.m(info->mGroup());
    if (slot.code >= 0) {
        // M7 and M8 may be on together (LinuxCNC allows both on one line).
        const int other = slot.code;
        if (info->mGroup() == MGroup::Coolant
            && ((other == 7 && t == 80) || (other == 8 && t == 70))) {
            d.coolant7and8 = true;
            return;
        }
        m_sink.error(code::kModalConflict, b.line, b.column(off),
                     other * 10 == t ? name + " appears twice on this line."
                                     : cat("M", std::to_string(other), " and ", name)
                                           + " belong to the same modal group; only one of "
                                             "them is allowed on a line.");
        d.bad = true;
        return;
    }
    slot = {t / 10, off, info};
}

} // namespace hexamill::gcode
