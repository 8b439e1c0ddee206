#pragma once

#include "gcode/code_table.h"
#include "gcode/cutter_comp.h"
#include "gcode/diagnostic_sink.h"
#include "gcode/lexer.h"
#include "gcode/splines.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/gcode/program.h"

#include <array>
#include <cstdint>
#include <vector>

namespace hexamill::gcode {

namespace ngc {
class Runner;
}

/// The modal state machine of RS-274/NGC (LinuxCNC's reading): executes one Block at a time in
/// LinuxCNC's order of execution and appends the resulting commands, in machine coordinates,
/// to a Program. A block with an error emits no commands (its plain modal codes - motion mode,
/// plane, units, distance and feed modes, coordinate system - still take effect, so that one
/// bad line does not make every following line wrong too).
class Interpreter
{
    // The language path reads and writes the state behind LinuxCNC's system parameters
    // (#5161 ..., #<_x>, ...) and emits the messages of (DEBUG, ...) comments.
    friend class ngc::Runner;

public:
    Interpreter(const ParseOptions &options, Program &program, DiagnosticSink &sink);

    void execute(const Block &block);
    /// The closing '%' delimiter: the program ends here.
    /// A closing '%' line; `opened`: the program started with one (else LinuxCNC refuses it).
    void endByPercent(std::uint32_t line, std::uint32_t column, bool opened);

    bool ended() const { return m_ended; }
    std::uint32_t endLine() const { return m_endLine; }
    /// Where the machine is (machine coordinates, mm and deg).
    const Position &position() const { return m_position; }
    /// The modal state now (the codes, spindle and tool; not the feed).
    ModalState modalState() const;
    /// Stores the state after the last line in Program::endModal and endFeedMmPerMin.
    void storeEndState() const;

private:
    /// One modal group's code on a line.
    struct Slot
    {
        std::int32_t code = -1;         ///< G: tenths; M: the M number; -1: none on this line
        std::uint32_t offset = 0;       ///< byte offset of its word in the line
        const CodeInfo *info = nullptr; ///< its entry in the code table

        Action action() const { return info ? info->action : Action::None; }
        bool ownsAxes() const { return info && info->ownsAxes(); }
    };
    /// The codes of one block sorted by modal group.
    struct Decoded
    {
        std::array<Slot, kGroupCount> gSlots;
        std::array<Slot, kMGroupCount> mSlots;
        bool coolant7and8 = false;
        bool ignoredWithWords = false; ///< an ignored M-code that takes P, Q, E or L (M62-M68)
        bool bad = false;

        Slot &g(Group group) { return gSlots[toIndex(group)]; }
        const Slot &g(Group group) const { return gSlots[toIndex(group)]; }
        Slot &m(MGroup group) { return mSlots[toIndex(group)]; }
        const Slot &m(MGroup group) const { return mSlots[toIndex(group)]; }
        /// A group-0 code or G43.1 takes the axis words for itself (no motion on that line).
        bool axesOwned() const
        {
            return g(Group::NonModal).ownsAxes() || g(Group::ToolLength).ownsAxes();
        }
    };
    struct ArcFrame;

    // interpreter.cpp: the line as a whole, in LinuxCNC's order of execution
    bool fastMove(const Block &b);
    void setFeed(const Block &b);
    bool checkRanges(const Block &b, double unit);
    void run(const Block &b, const Decoded &d);
    void emitMessages(const Block &b);
    void spindleSpeed(const Block &b, const Decoded &d);
    void toolChange(const Block &b, const Decoded &d);
    void spindleCodes(const Block &b, const Decoded &d);
    void dwell(const Block &b, const Decoded &d);
    void pathMode(const Block &b, const Decoded &d);
    int resolveMotion(const Block &b, const Decoded &d);
    void runMotion(const Block &b, const Decoded &d, int motion);
    void stopCodes(const Block &b, const Decoded &d);
    void endProgram(std::uint32_t line, std::uint32_t column, std::uint32_t how);
    std::uint32_t usedWords(const Block &b, const Decoded &d) const;
    void warnUnused(const Block &b, std::uint32_t used);

    // interpreter_decode.cpp: the code table, modal conflicts
    void decode(const Block &b, Decoded &d);
    void decodeG(const Block &b, std::size_t i, Decoded &d);
    void decodeM(const Block &b, std::size_t i, Decoded &d);

    // interpreter_modal.cpp: modal state, offsets, tools, homes
    void applyModal(const Decoded &d);
    void applyErrorLine(const Block &b, const Decoded &d);
    void toolLengthCodes(const Block &b, const Decoded &d);
    void nonModalCodes(const Block &b, const Decoded &d);
    void setCoordinateSystem(const Block &b, std::uint32_t column);
    void setAxisOffset(const Block &b, const CodeInfo &info, std::uint32_t column);
    void home(const Block &b, int code, std::uint32_t column);
    void emitToolOffset(int tool, double lengthMm, std::uint32_t line, std::uint32_t column);
    double toolLength(int tool, std::uint32_t line, std::uint32_t column);

    // interpreter_frames.cpp: the tool table changed by the program (G10 L1/L10/L11), G43.2
    void setToolEntry(const Block &b, int l, std::uint32_t column);
    void addToolLength(const Block &b, std::uint32_t column);
    // interpreter_probe.cpp: G38.2 ... G38.5 (no probe: it never trips)
    static bool isProbe(int motion) { return motion >= 382 && motion <= 385; }
    void probe(const Block &b, int motion, std::uint32_t column);
    // interpreter_state.cpp: M70 ... M73 (save and restore the modal state)
    struct SavedModal;
    SavedModal captureModal() const;
    void modalStateCodes(const Block &b, const Decoded &d, const SavedModal &before);
    void restoreModal(const SavedModal &s, std::uint32_t line, std::uint32_t column);
    void restoreCompensation(int code, std::uint32_t line, std::uint32_t column);
    /// A subroutine call opens a new level of saved modal state; leaving it restores the state
    /// saved by M73 there (at the endsub or return line).
    void enterCallLevel();
    void leaveCallLevel(std::uint32_t line, std::uint32_t column);
    // interpreter_frames.cpp: the XY rotation of a coordinate system (G10 L2 R). LinuxCNC's
    // frame: machine = origin + R(rotation) * (program + G52/G92 offset) in X and Y.
    bool rotated() const { return m_rotationDeg[static_cast<std::size_t>(m_coordSystem)] != 0.0; }
    /// program + G52/G92 offset [mm, deg] of a machine point in coordinate system `system`.
    Position framePoint(const Position &machine, int system) const;
    /// The program coordinates [mm, deg] of a machine point in the active frame.
    Position programOf(const Position &machine) const;
    Position machineOf(const Position &program) const;
    Position rotatedTarget(const Block &b) const;
    void rotateOffset(double &dx, double &dy) const;
    void setOriginRotated(const Block &b, std::size_t system);
    /// "@distance ^angle" as the X and Y words they mean (an error marks the block).
    void polarToXY(Block &b);
    struct PolarStep;
    /// The X and Y step [program units] of a G91 polar move from (x0, y0), the program's XY;
    /// false at the XY zero, where the current angle is not defined.
    static bool polarStep(double x0, double y0, const PolarStep &p, double &dx, double &dy);

    // interpreter_motion.cpp: moves and arcs
    void move(const Block &b, int motion, bool machineCoords, std::uint32_t column);
    [[gnu::always_inline]] inline bool feedOf(const Block &b, int motion, const Position &end,
                                              std::uint32_t column, double &value);
    bool arc(const Block &b, bool clockwise, const Position &end, std::uint32_t column,
             ArcData &out);
    bool centreFromIjk(const Block &b, const ArcFrame &f, std::uint32_t column, double &centre0,
                       double &centre1);
    bool centreFromRadius(const Block &b, const ArcFrame &f, bool clockwise, std::uint32_t column,
                          double &centre0, double &centre1);
    Position target(const Block &b, bool machineCoords) const;

    // interpreter_splines.cpp: G5, G5.1, G5.2 ... G5.3 (the work is done by its Splines)
    struct Splines;
    /// Runs a spline code; true when `motion` was one. Any other motion while a NURBS block is
    /// open drops the block (as LinuxCNC does), with a warning.
    bool splineMotion(const Block &b, int motion, bool codeOnLine, bool machineCoords,
                      std::uint32_t column);
    void dropNurbs(std::uint32_t line, std::uint32_t column, const std::string &why);

    Command &emit(CommandKind kind, std::uint32_t line, std::uint32_t column);
    Command &emitMotion(std::uint32_t line, std::uint32_t column, int motion, const Position &end,
                        double value, std::uint8_t flags, const ArcData *arc);
    void recordFrame();

    // interpreter_cycles.cpp: canned cycles as rapids, feeds, dwells and spindle commands
    struct CycleSetup;
    void cannedCycle(const Block &b, const Decoded &d, int motion, std::uint32_t column);
    bool cycleChecks(const Block &b, const Decoded &d, int motion, std::uint32_t column);
    bool cycleSpindleChecks(const Block &b, int motion, std::uint32_t column);
    bool cycleWords(const Block &b, int motion, std::uint32_t column, CycleSetup &s);
    bool cycleDwellAndPeck(const Block &b, int motion, std::uint32_t column, bool repeat,
                           CycleSetup &s);
    bool cycleBackBore(const Block &b, std::uint32_t column, bool repeat);
    void cycleGeometry(const Block &b, CycleSetup &s);
    void cycleRun(int motion, CycleSetup &s);
    /// Where the tool is along axis k, in program units of the cycle's frame.
    double cycleAt(const CycleSetup &s, std::size_t k) const;
    void cycleHole(int motion, const CycleSetup &s, double clear);
    void cycleBackBoreHole(const CycleSetup &s, double clear);
    void cycleMove(const CycleSetup &s, bool rapid, double a0, double a1, double level);
    void cycleDwell(const CycleSetup &s);
    void cycleSpindle(const CycleSetup &s, int how);
    void recordModal();
    const char *unitName() const { return m_inch ? "in" : "mm"; }

    // cutter_comp.cpp: cutter radius compensation (G40 G41 G42 G41.1 G42.1)
    bool compAllows(const Block &b, const Decoded &d);
    bool compAllowsMotion(const Block &b, const Decoded &d);
    void compCodes(const Block &b, const Decoded &d);
    /// G41/G42 (code 410, 420, 411, 421) at `column`; `lineWords`: D and L come from the line.
    void compTurnOn(const Block &b, int code, std::uint32_t column, bool lineWords);
    void compOff();
    void compLose();
    void compMove(const Block &b, int motion, const Position &end, std::uint32_t column,
                  double value, std::uint8_t flags, const ArcData &arc);
    void compEntry(const Block &b, int motion, const Position &end, std::uint32_t column,
                   double value, std::uint8_t flags, const ArcData &arc,
                   const comp::Element &programmed, const comp::Element &offset);
    void compCorner(const Block &b, int motion, const Position &end, std::uint32_t column,
                    double value, std::uint8_t flags, const ArcData &arc,
                    const comp::Element &programmed, const comp::Element &offset);
    Command &placeMessage();

    const ParseOptions &m_options;
    Program &m_program;
    DiagnosticSink &m_sink;

    Position m_position;
    std::array<Position, 9> m_workOffsets;
    Position m_g92{};
    Position m_g92Saved{};
    Position m_home28;
    Position m_home30;
    double m_unit = 1.0; ///< mm per program length unit
    bool m_inch = false;
    bool m_incremental = false;
    bool m_arcAbsolute = false;
    bool m_inverseTime = false;
    bool m_otherPlane = false; ///< G17.1 / G18.1 / G19.1 (UV, UW, VW): no arcs possible
    Plane m_plane = Plane::XY;
    int m_motion = -1; ///< G0/G1/G2/G3 in tenths, -1 none (G80, start), kUnknownMotion
    static constexpr int kUnknownMotion = -2; ///< an unsupported motion mode (G81, G38.2, ...)
    // Canned cycles: the words a repeated cycle may leave out (program units, seconds), the
    // level its series started from, and the retract mode (G99 R plane, as rs274 starts).
    double m_cycleR = 0.0, m_cycleZ = 0.0, m_cycleP = 0.0, m_cycleQ = 0.0, m_cycleLevel = 0.0;
    std::array<double, 3> m_cycleIJK{}; ///< G87's I J K
    /// G91 "@ ^" on a canned cycle with L repeats: LinuxCNC applies the polar step anew from
    /// where each repeat starts (the first step is already in the line's X and Y words).
    struct PolarStep
    {
        bool on = false;
        std::uint8_t words = 0;           ///< bit 0: @ given, bit 1: ^ given
        double radius = 0.0, angle = 0.0; ///< [program units, deg]
        std::uint32_t column = 0;         ///< of the first polar word, for errors
    };
    PolarStep m_polarStep;
    bool m_retractToR = true;
    CompState m_comp; ///< cutter radius compensation
    int m_coordSystem = 0;
    double m_feedMmPerMin = 0.0;     ///< [mm/min] (0: no feed set)
    double m_feedWord = 0.0;         ///< F as written (deg/min for rotary-only moves)
    bool m_feedClearedByG94 = false; ///< the feed was forgotten on leaving G93
    double m_spindleRpm = 0.0;
    int m_spindle = 5; ///< 3, 4 or 5
    int m_selectedTool = 0;
    int m_currentTool = 0;
    double m_toolLengthMm = 0.0;     ///< the tool length offset in effect
    int m_toolLengthCode = 490;      ///< G43 (430), G43.1 (431), G49 (490)
    int m_pathMode = 640;            ///< G61 (610), G61.1 (611), G64 (640)
    double m_pathToleranceMm = -1.0; ///< G64 P [mm]; -1 the machine's default
    bool m_ended = false;
    std::uint32_t m_endLine = 0;
    // After a line that could not be read (a parameter, an expression, a bad number), what it
    // would have set is unknown: the following lines are not checked or emitted against a
    // guessed state (no cascade of follow-up errors, no invented path).
    std::uint8_t m_unknownAxes = 0;    ///< bit i: machine position of axis i unknown
    std::uint8_t m_unknownOffsets = 0; ///< bit i: work or G92 offset of axis i unknown
    bool m_feedUnknown = false;
    int m_oWordDepth = 0;           ///< inside O-word sub/if/while: M2/M30 there may never run
    std::vector<int> m_warnedTools; ///< tools already reported missing from the table

    // The tool table as the program changed it (G10 L1/L10/L11); starts as the options' table.
    ToolTable m_tools;
    double m_unitsFeedMmPerMin = 0.0; ///< the last G94 feed [mm/min]: probes use it in G93 too
    // The last probe (G38.n): where it ended in program coordinates, for #5061 ... #5070.
    Position m_probeEnd{};
    std::uint32_t m_probeCount = 0;
    // M70 ... M73: the path mode in force (restored by M72), the saved states by call level.
    std::vector<SavedModal> m_savedModal;
    std::array<double, 9> m_rotationDeg{}; ///< G10 L2 R of G54 ... G59.3 [deg, CCW about Z]
    splines::SplineState m_spline;
};

/// What M70 and M73 save and M72 restores (LinuxCNC's list; the motion mode is not in it).
struct Interpreter::SavedModal
{
    bool valid = false;
    bool autoRestore = false; ///< saved by M73: restored when the subroutine returns
    bool inch = false;
    bool incremental = false;
    bool arcAbsolute = false;
    bool inverseTime = false;
    bool otherPlane = false;
    int compensation = 400; ///< G40, G41 or G42 (410, 420): the side, not the radius
    Plane plane = Plane::XY;
    int coordSystem = 0;
    int spindle = 5;
    int pathCode = 640;
    double pathTolerance = -1.0;
    double feedMmPerMin = 0.0;
    double feedWord = 0.0;
    double unitsFeedMmPerMin = 0.0;
    double spindleRpm = 0.0;
    double toolLengthMm = 0.0;
};

} // namespace hexamill::gcode
