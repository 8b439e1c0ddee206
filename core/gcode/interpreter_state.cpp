// Saving and restoring the modal state: M70 (save), M71 (discard), M72 (restore), M73 (save,
// restored when the subroutine returns), with LinuxCNC 2.9's rules measured with rs274 -g:
// - each call level has its own saved state (a call opens a level, its return closes it);
// - they run after the spindle codes of their line (order of execution): M70 and M73 save
//   F and S as that line set them, but the modal G-codes as they were before the line; M72's
//   restore is followed by the line's own modal G-codes;
// - the motion mode is not saved; the saved feed comes back even when G94 replaces G93;
// - M72 with nothing saved at its level is an error; M2 does not restore M73's state;
// - cutter compensation is saved as its side (G40, G41, G42): M72 turns it off, or on with
//   the radius of the tool in the spindle, or refuses to change sides while it is on.

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

namespace hexamill::gcode {

using namespace interp;

Interpreter::SavedModal Interpreter::captureModal() const
{
    SavedModal s;
    s.valid = true;
    s.inch = m_inch;
    s.incremental = m_incremental;
    s.arcAbsolute = m_arcAbsolute;
    s.inverseTime = m_inverseTime;
    s.otherPlane = m_otherPlane;
    s.compensation = m_comp.code / 10 * 10;
    s.plane = m_plane;
    s.coordSystem = m_coordSystem;
    s.spindle = m_spindle;
    s.pathCode = m_pathMode;
    s.pathTolerance = m_pathToleranceMm;
    s.feedMmPerMin = m_feedMmPerMin;
    s.feedWord = m_feedWord;
    s.unitsFeedMmPerMin = m_unitsFeedMmPerMin;
    s.spindleRpm = m_spindleRpm;
    s.toolLengthMm = m_toolLengthMm;
    return s;
}

void Interpreter::modalStateCodes(const Block &b, const Decoded &d, const SavedModal &before)
{
    const Slot &slot = d.m(MGroup::ModalState);
    SavedModal &saved = m_savedModal.back();
    const std::uint32_t column = b.column(slot.offset);
    switch (slot.action()) {
    case Action::SaveModal: {
        // The feed mode, F, S and the spindle ran before this step; the rest of the line's
        // modal codes run after it.
        const SavedModal now = captureModal();
        saved = before;
        saved.inverseTime = now.inverseTime;
        saved.feedMmPerMin = now.feedMmPerMin;
        saved.feedWord = now.feedWord;
        saved.unitsFeedMmPerMin = now.unitsFeedMmPerMin;
        saved.spindleRpm = now.spindleRpm;
        saved.spindle = now.spindle;
        saved.autoRestore = slot.info->param == 1;
        break;
    }
    case Action::InvalidateModal:
        saved = SavedModal{};
        break;
    case Action::RestoreModal: {
        if (!saved.valid) {
            m_sink.error(code::kModalState, b.line, column,
                         "M72 has no modal state to restore: save it with M70 (or M73) first, "
                         "at the same call level (M71 discards it).");
            return;
        }
        restoreModal(saved, b.line, column);
        // The line's own plane, units, distance mode, coordinate system ... come after M72.
        Decoded rest = d;
        rest.g(Group::FeedMode) = Slot{};
        applyModal(rest);
        break;
    }
    default:
        break;
    }
}

void Interpreter::restoreModal(const SavedModal &s, std::uint32_t line, std::uint32_t column)
{
    m_inch = s.inch;
    m_unit = m_inch ? kMmPerInch : 1.0;
    m_feedMmPerMin = s.feedMmPerMin;
    m_feedWord = s.feedWord;
    m_unitsFeedMmPerMin = s.unitsFeedMmPerMin;
    m_feedUnknown = false;
    m_feedClearedByG94 = false;
    // (Leaving G93 this way clears the feed, and the saved one follows: rs274 prints
    // SET_FEED_RATE(0) and then the saved rate.)
    m_inverseTime = s.inverseTime;
    if (s.spindle != m_spindle || (s.spindle != 5 && s.spindleRpm != m_spindleRpm)) {
        Command &c = emit(CommandKind::Spindle, line, column);
        c.aux = static_cast<std::uint32_t>(s.spindle);
        c.value = s.spindleRpm;
    }
    m_spindle = s.spindle;
    m_spindleRpm = s.spindleRpm;
    if (m_comp.active() && (s.plane != m_plane || s.otherPlane != m_otherPlane)) {
        // rs274 restores the plane before G40 and refuses it ("Cannot change planes with
        // cutter radius compensation on"); the offsets of this plane mean nothing in the other.
        m_sink.error(code::kCutterComp, line, column,
                     cat("M72 cannot restore another plane while cutter radius compensation is "
                         "on (",
                         gName(m_comp.code), "); turn it off with G40 first."));
        compLose();
    }
    m_plane = s.plane;
    m_otherPlane = s.otherPlane;
    restoreCompensation(s.compensation, line, column);
    if (s.toolLengthMm != m_toolLengthMm)
        emitToolOffset(m_currentTool, s.toolLengthMm, line, column);
    m_coordSystem = s.coordSystem;
    if (s.pathCode != m_pathMode || s.pathTolerance != m_pathToleranceMm) {
        m_pathMode = s.pathCode;
        m_pathToleranceMm = s.pathTolerance;
        Command &c = emit(CommandKind::PathMode, line, column);
        c.value = s.pathTolerance;
        c.aux = static_cast<std::uint32_t>(s.pathCode);
    }
    m_incremental = s.incremental;
    m_arcAbsolute = s.arcAbsolute;
}

void Interpreter::restoreCompensation(int code, std::uint32_t line, std::uint32_t column)
{
    // rs274 -g: M72 runs G40, or a bare G41/G42 (the radius of the tool in the spindle, not
    // the saved D), when the saved side differs; from one side to the other it is refused as
    // G41 while G42 is on.
    const int now = m_comp.code / 10 * 10;
    if (code == now)
        return;
    if (code == 400) {
        compOff();
        return;
    }
    Block none;
    none.line = line;
    compTurnOn(none, code, column, false);
}

void Interpreter::enterCallLevel()
{
    m_savedModal.emplace_back();
}

void Interpreter::leaveCallLevel(std::uint32_t line, std::uint32_t column)
{
    if (m_savedModal.size() <= 1)
        return;
    const SavedModal saved = m_savedModal.back();
    m_savedModal.pop_back();
    if (saved.valid && saved.autoRestore)
        restoreModal(saved, line, column);
}

} // namespace hexamill::gcode
