// What manual operation (MDI, jog) needs from the core: the interpreter's modal state per
// command and carried from one parse to the next, a program started from where the machine
// stands, and how far a jog can go before a limit.

#include "hexamill/common/units.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/reach.h"
#include "hexamill/validate/validator.h"

#include <QTest>

#include <cmath>

using namespace hexamill;

namespace {

gcode::Program parseWith(const std::string &text, const gcode::ParseOptions &base)
{
    gcode::ParseOptions o = base;
    o.fileName = "mdi";
    return gcode::parseProgram(text, o);
}

gcode::ParseOptions machineOptions()
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.recordModal = true;
    return o;
}

const gcode::Command &lastMotion(const gcode::Program &p)
{
    for (std::size_t i = p.commands.size(); i-- > 0;)
        if (p.commands[i].isMotion())
            return p.commands[i];
    qFatal("no motion");
}

} // namespace

class TestManualCore : public QObject
{
    Q_OBJECT

private slots:
    void modalStatePerCommand();
    void modalStateNotRecordedByDefault();
    void modalStateCarriesOver();
    void workFrameInTheStateAndG92CarriesOver();
    void toolAndSpindleInTheState();
    void programStartsWhereTheMachineStands();
    void reachStopsBeforeTheStroke();
    void reachAlongRotaryAxis();
    void reachUnlimitedInsideTheWorkspace();
};

void TestManualCore::modalStatePerCommand()
{
    gcode::ParseOptions o = machineOptions();
    o.workOffsets[1] = {10, 0, 0, 0, 0, 0};
    const gcode::Program p = parseWith("G1 X1 F100\nG55 G20 G91\nG1 X0.1\nG18 G61 G0 Z0.1\n", o);
    QVERIFY(!p.hasErrors());
    QCOMPARE(p.commands.size(), std::size_t(4)); // X1, X0.1, path mode, Z0.1
    const gcode::ModalState &first = p.modalAt(0);
    QCOMPARE(int(first.motion), 10);
    QCOMPARE(int(first.coordSystem), 0);
    QVERIFY(!first.inch && !first.incremental);
    const gcode::ModalState &second = p.modalAt(1);
    QCOMPARE(int(second.coordSystem), 1); // G55
    QVERIFY(second.inch);                 // G20
    QVERIFY(second.incremental);          // G91
    QCOMPARE(second.plane, gcode::Plane::XY);
    const gcode::ModalState &last = p.modalAt(3);
    QCOMPARE(last.plane, gcode::Plane::ZX);
    QCOMPARE(int(last.pathMode), 610);
    QCOMPARE(int(last.motion), 0);
    // Spans only where the state changes: line 4's modal codes apply before its G61 command
    // and its move, which share one span.
    QCOMPARE(p.modal.size(), std::size_t(3));
    QVERIFY(p.modalAt(2) == last);
    QVERIFY(p.endModal == last);
    QCOMPARE(p.endFeedMmPerMin, 100.0); // F100 under G21, kept in mm/min
}

void TestManualCore::modalStateNotRecordedByDefault()
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    const gcode::Program p = parseWith("G91 G1 X1 F100\n", o);
    QVERIFY(p.modal.empty());
    QVERIFY(p.endModal.incremental); // (always set)
}

void TestManualCore::modalStateCarriesOver()
{
    // One MDI line leaves G20 G91 and a feed; the next starts from there.
    gcode::ParseOptions o = machineOptions();
    const gcode::Program a = parseWith("G20 G91 F10", o);
    QVERIFY(!a.hasErrors());
    QVERIFY(a.commands.empty());
    o.modal = a.endModal;
    o.feedMmPerMin = a.endFeedMmPerMin;
    QCOMPARE(o.feedMmPerMin, 254.0);
    const gcode::Program b = parseWith("G1 X1", o);
    QVERIFY2(!b.hasErrors(), b.diagnostics.empty() ? "" : b.diagnostics[0].message.c_str());
    const gcode::Command &m = lastMotion(b);
    QCOMPARE(m.end[0], 25.4); // incremental inches from X0
    QCOMPARE(m.value, 254.0); // F10 in/min
    QVERIFY(b.endModal.inch && b.endModal.incremental);
}

void TestManualCore::workFrameInTheStateAndG92CarriesOver()
{
    // The state names where program zero is at each command: the active system's origin
    // (as G10 L2 changed it) and the G92 offset, for the read-out's work coordinates.
    gcode::ParseOptions o = machineOptions();
    o.workOffsets[1] = {5.0, 0.0, -10.0, 0.0, 0.0, 0.0};
    const gcode::Program p = parseWith("G55 G1 X1 F300\nG92 X0\nG1 Y1\nG10 L2 P2 X7\nG1 Y2\n", o);
    QVERIFY2(!p.hasErrors(), p.diagnostics.empty() ? "" : p.diagnostics[0].message.c_str());
    QCOMPARE(p.commands.size(), std::size_t(3));
    const gcode::ModalState &first = p.modalAt(0);
    QCOMPARE(int(first.coordSystem), 1);
    QCOMPARE(first.workOrigin[0], 5.0);
    QCOMPARE(first.workOrigin[2], -10.0);
    QCOMPARE(first.localOffset[0], 0.0);
    // G92 X0 at machine X6: the G92 offset is 1 (6 - 5 - 0).
    const gcode::ModalState &second = p.modalAt(1);
    QCOMPARE(second.localOffset[0], 1.0);
    QCOMPARE(p.modalAt(2).workOrigin[0], 7.0);
    // The next parse (the next MDI command) keeps G92: X0 is where G92 put it, plus the
    // new G55 origin from the options (5: G10 in a program changes only its own parse).
    o.modal = p.endModal;
    o.feedMmPerMin = p.endFeedMmPerMin;
    const gcode::Program next = parseWith("G1 X0", o);
    QVERIFY2(!next.hasErrors(),
             next.diagnostics.empty() ? "" : next.diagnostics[0].message.c_str());
    QCOMPARE(lastMotion(next).end[0], 6.0);
    // G92.1 ends it.
    const gcode::Program cleared = parseWith("G92.1\nG1 X0", o);
    QCOMPARE(lastMotion(cleared).end[0], 5.0);
    QCOMPARE(cleared.endModal.localOffset[0], 0.0);
}

void TestManualCore::toolAndSpindleInTheState()
{
    gcode::ParseOptions o = machineOptions();
    o.tools[3] = gcode::ToolEntry{40.0, 6.0, "end mill"};
    const gcode::Program p = parseWith("T3 M6\nG43 H3\nS12000 M3\nG1 X1 F300\n", o);
    QVERIFY(!p.hasErrors());
    const gcode::ModalState &m = p.modalAt(p.commands.size() - 1);
    QCOMPARE(m.tool, 3);
    QCOMPARE(int(m.toolLength), 430);
    QCOMPARE(m.toolLengthMm, 40.0);
    QCOMPARE(int(m.spindle), 3);
    QCOMPARE(m.spindleRpm, 12000.0);
    // The next parse starts with the tool's length applied.
    o.modal = p.endModal;
    const gcode::Program next = parseWith("G1 X2 F300", o);
    QCOMPARE(next.startToolOffset.z(), defaultMachine().toolOffset.z() + 40.0);
}

void TestManualCore::programStartsWhereTheMachineStands()
{
    // A machine left at X50 Z480: an incremental program moves from there, and validation
    // sees its first move from there (not from home).
    gcode::ParseOptions o = machineOptions();
    o.start = {50.0, 0.0, 480.0, 0.0, 0.0, 0.0};
    auto p = std::make_shared<gcode::Program>(parseWith("G91 G1 X10 F600\n", o));
    QCOMPARE(p->start[0], 50.0);
    QCOMPARE(lastMotion(*p).end[0], 60.0);
    const validate::Validation v = validate::validateProgram(p, defaultMachine());
    QVERIFY(v.report.valid());
    QCOMPARE(v.trajectory->startPose().position.x(), 50.0);
    QCOMPARE(v.trajectory->startPose().position.z(), 480.0);
}

void TestManualCore::reachStopsBeforeTheStroke()
{
    // Upwards from home the legs shorten: the stroke minimum (490 mm, legs 500.17 at home)
    // ends the jog about 10 mm up.
    const MachineModel m = defaultMachine();
    Vector6d up = Vector6d::Zero();
    up[2] = 1.0;
    const validate::Reach r = validate::reachAlong(m, m.toolOffset, m.home, up, 100.0);
    QCOMPARE(r.stop.limit, validate::PoseLimit::StrokeMin);
    QVERIFY2(r.distance > 5.0 && r.distance < 20.0, qPrintable(QString::number(r.distance)));
    const Pose end = Pose::fromVector(m.home.toVector() + r.distance * up);
    QVERIFY(validate::checkPose(m, m.toolOffset, end).ok());
    const LegVector l = inverseKinematics(m, end);
    QVERIFY(l.minCoeff() >= m.actuators[0].strokeMinMm);
    QVERIFY(l.minCoeff() < m.actuators[0].strokeMinMm + 0.02); // within margin + bisection
    const Pose beyond = Pose::fromVector(m.home.toVector() + (r.distance + 0.02) * up);
    QVERIFY(!validate::checkPose(m, m.toolOffset, beyond).ok());
    QVERIFY(validate::poseLimitText(r.stop).find("stroke minimum") != std::string::npos);
}

void TestManualCore::reachAlongRotaryAxis()
{
    const MachineModel m = defaultMachine();
    Vector6d tilt = Vector6d::Zero();
    tilt[3] = 1.0; // A
    const validate::Reach r = validate::reachAlong(m, m.toolOffset, m.home, tilt, degToRad(90));
    QVERIFY(!r.stop.ok());
    QVERIFY(r.distance > 0.0 && r.distance < degToRad(90));
    const Pose end = Pose::fromVector(m.home.toVector() + r.distance * tilt);
    QVERIFY(validate::checkPose(m, m.toolOffset, end).ok());
}

void TestManualCore::reachUnlimitedInsideTheWorkspace()
{
    const MachineModel m = defaultMachine();
    Vector6d x = Vector6d::Zero();
    x[0] = 1.0;
    const validate::Reach r = validate::reachAlong(m, m.toolOffset, m.home, x, 1.0);
    QVERIFY(r.stop.ok());
    QCOMPARE(r.distance, 1.0);
}

QTEST_GUILESS_MAIN(TestManualCore)
#include "tst_manual_core.moc"
