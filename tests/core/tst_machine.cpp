// Machine files: the default machine, JSON round trips, every kind of bad file, atomic save.

#include "hexamill/kinematics/machine_check.h"
#include "hexamill/machine/machine_model.h"
#include "testutil.h"

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>
#include <nlohmann/json.hpp>

using namespace hexamill;
using nlohmann::json;

namespace {

json paperJson()
{
    return json::parse(defaultMachineJson());
}

bool sameMachine(const MachineModel &a, const MachineModel &b)
{
    // Compare through the canonical text: every field is written.
    return machineToJson(a) == machineToJson(b);
}

bool hasError(const MachineLoadResult &r, const std::string &needle)
{
    for (const Diagnostic &d : r.diagnostics)
        if (d.severity == Severity::Error && formatDiagnostic(d).find(needle) != std::string::npos)
            return true;
    return false;
}

} // namespace

class TestMachine : public QObject
{
    Q_OBJECT

private slots:
    void defaultMachineIsThePaperMachine();
    void noLoadSpeedAndDerivedLimits();
    void jsonRoundTrip();
    void explicitJointsRoundTrip();
    void perActuatorLimits();
    void missingDynamicsAreDerived();
    void badFiles_data();
    void badFiles();
    void syntaxErrorHasLineAndColumn();
    void unknownKeyWarns();
    void saveIsAtomic();
    void saveFailureKeepsOldFile();
};

void TestMachine::defaultMachineIsThePaperMachine()
{
    const MachineModel &m = defaultMachine();
    QCOMPARE(m.base.radiusMm, 350.0);
    QCOMPARE(m.platform.radiusMm, 170.0);
    const std::array<double, 6> base{80, 100, 200, 220, 320, 340};
    const std::array<double, 6> plat{45, 135, 165, 255, 285, 15};
    for (int i = 0; i < 6; ++i) {
        // Radians inside, exactly what the file's degrees give, and the degrees back.
        QCOMPARE(m.base.anglesRad[i], degToRad(base[i]));
        QCOMPARE(m.platform.anglesRad[i], degToRad(plat[i]));
        QCOMPARE(degreesOf(m.base.anglesRad[i]), base[i]);
        QCOMPARE(degreesOf(m.platform.anglesRad[i]), plat[i]);
    }
    // Read without the kinematics (machine/ is a leaf), yet it passes the full check.
    QVERIFY(checkMachine(m, "paper.json").empty());
    QVERIFY(m.machineOffset.isApprox(Eigen::Vector3d(0, 0, 1093)));
    QVERIFY(m.toolOffset.isApprox(Eigen::Vector3d(0, 0, 150)));
    QVERIFY(m.home.position.isApprox(Eigen::Vector3d(0, 0, 500)));
    for (const ActuatorLimits &a : m.actuators) {
        QCOMPARE(a.strokeMinMm, 490.0);
        QCOMPARE(a.strokeMaxMm, 740.0);
    }
    QCOMPARE(m.drive.motor.resistanceOhm, 2.78);
    QCOMPARE(m.drive.motor.inductanceH, 7.48e-3);
    QCOMPARE(m.drive.motor.viscousFrictionNmsPerRad, 24.8e-3);
    QCOMPARE(m.drive.motor.inertiaKgM2, 1.067e-3);
    QCOMPARE(m.drive.motor.torqueConstantNmPerA, 0.896);
    QCOMPARE(m.drive.motor.backEmfConstantVsPerRad, 0.896);
    QCOMPARE(m.drive.screwLeadMmPerRad, 1.18);
    QCOMPARE(m.drive.supplyVoltageV, 24.0);
    // Base joints really are at the radius and angle given.
    QVERIFY(std::abs(m.baseJoints[0].x() - 350 * std::cos(80 * M_PI / 180)) < 1e-12);
    QVERIFY(std::abs(m.platformJoints[5].y() - 170 * std::sin(15 * M_PI / 180)) < 1e-12);
}

void TestMachine::noLoadSpeedAndDerivedLimits()
{
    const MachineModel &m = defaultMachine();
    QCOMPARE(QString::number(noLoadLegSpeedMmPerS(m.drive), 'f', 1), QStringLiteral("29.1"));
    const ActuatorLimits d = deriveActuatorLimits(m.drive, 490, 740);
    QVERIFY(std::abs(d.maxVelocityMmPerS - 0.8 * 29.10746) < 1e-3);
    // The file's limits are the derived ones rounded down: never above what the drive gives.
    for (const ActuatorLimits &a : m.actuators) {
        QVERIFY(a.maxVelocityMmPerS <= d.maxVelocityMmPerS);
        QVERIFY(a.maxAccelerationMmPerS2 <= d.maxAccelerationMmPerS2);
        QVERIFY(a.maxJerkMmPerS3 <= d.maxJerkMmPerS3);
    }
}

void TestMachine::jsonRoundTrip()
{
    const MachineModel &m = defaultMachine();
    const std::string text = machineToJson(m);
    const MachineLoadResult back = parseMachineJson(text, "roundtrip.json");
    QVERIFY2(back.ok(), back.errorText().c_str());
    QVERIFY(back.diagnostics.empty());
    QVERIFY(sameMachine(m, *back.machine));
    QCOMPARE(machineToJson(*back.machine), text);

    // Every edited field survives.
    MachineModel edited = m;
    edited.name = "edited";
    edited.toolOffset = {1, 2, 160};
    edited.machineOffset.z() = 1100;
    edited.home.angles = {0.01, -0.02, 0.03};
    edited.drive.coulombFrictionNm = 0.05;
    edited.sensor.noiseStdDevMm = 0.01;
    edited.sensor.adcBits = 12;
    edited.sensor.seed = 99;
    edited.control.lengthKp = 12.5;
    edited.control.rateFeedForward = false;
    edited.planner.maxConditionNumber = 77;
    edited.jointLimits.platformMaxRad = degToRad(33);
    const MachineLoadResult e = parseMachineJson(machineToJson(edited), "edited.json");
    QVERIFY2(e.ok(), e.errorText().c_str());
    QVERIFY(sameMachine(edited, *e.machine));
    QCOMPARE(e.machine->sensor.seed, std::uint64_t(99));
    QVERIFY(!e.machine->control.rateFeedForward);

    // The realistic profile: every value written, read back the same; a file that names the
    // profile and gives one field keeps the profile's other values.
    MachineModel realistic = m;
    applyFidelityProfile(realistic, FidelityProfile::Realistic);
    realistic.load.cuttingForceN = {0, 0, 0};
    realistic.control.backlashCompensationMm = 0.04;
    const MachineLoadResult rr = parseMachineJson(machineToJson(realistic), "realistic.json");
    QVERIFY2(rr.ok(), rr.errorText().c_str());
    QVERIFY(sameMachine(realistic, *rr.machine));
    json named = json::parse(machineToJson(m));
    named["profile"] = "realistic";
    named.erase("sensor");
    named.erase("load");
    named["drive"].erase("backlashMm");
    named["drive"]["currentLimitA"] = 5.0;
    const MachineLoadResult n = parseMachineJson(named.dump(), "named.json");
    QVERIFY2(n.ok(), n.errorText().c_str());
    QCOMPARE(n.machine->profile, std::string("realistic"));
    QCOMPARE(n.machine->sensor.adcBits, 10);
    QCOMPARE(n.machine->drive.backlashMm, 0.05);
    QCOMPARE(n.machine->drive.currentLimitA, 5.0);
    QCOMPARE(n.machine->load.massKg, 6.0);
    QCOMPARE(n.machine->drive.coulombFrictionNm, 0.0); // the file gave it: 0

    // Degrees kept in radians are written as they were given, also where
    // radToDeg(degToRad(x)) != x (359.7, 0.3, ...).
    json j = json::parse(machineToJson(m));
    j["base"]["anglesDeg"] = json::array({80.3, 100.7, 200.1, 219.9, 320.05, -359.7});
    j["jointLimits"]["baseMaxDeg"] = 37.3;
    j["jointLimits"]["platformMaxDeg"] = 41.17;
    const std::string given = j.dump(2) + "\n";
    const MachineLoadResult odd = readMachineJson(given, "odd.json"); // geometry aside
    QVERIFY2(odd.ok(), odd.errorText().c_str());
    QCOMPARE(machineToJson(*odd.machine), given);
}

void TestMachine::explicitJointsRoundTrip()
{
    const MachineModel &m = defaultMachine();
    json j = paperJson();
    json pts = json::array();
    for (const Eigen::Vector3d &p : m.baseJoints)
        pts.push_back({p.x(), p.y(), p.z()});
    j["base"] = json{{"jointsMm", pts}};
    const MachineLoadResult r = parseMachineJson(j.dump(), "explicit.json");
    QVERIFY2(r.ok(), r.errorText().c_str());
    QVERIFY(r.machine->base.explicitPoints);
    for (int i = 0; i < 6; ++i)
        QVERIFY((r.machine->baseJoints[i] - m.baseJoints[i]).norm() < 1e-12);
    const MachineLoadResult back = parseMachineJson(machineToJson(*r.machine), "explicit2.json");
    QVERIFY(back.ok());
    QVERIFY(back.machine->base.explicitPoints);
    QVERIFY(sameMachine(*r.machine, *back.machine));
}

void TestMachine::perActuatorLimits()
{
    json j = paperJson();
    json arr = json::array();
    for (int i = 0; i < 6; ++i) {
        json a = j["actuators"];
        a["maxVelocityMmPerS"] = 10.0 + i;
        arr.push_back(a);
    }
    j["actuators"] = arr;
    const MachineLoadResult r = parseMachineJson(j.dump(), "per-actuator.json");
    QVERIFY2(r.ok(), r.errorText().c_str());
    for (int i = 0; i < 6; ++i)
        QCOMPARE(r.machine->actuators[i].maxVelocityMmPerS, 10.0 + i);
    const MachineLoadResult back = parseMachineJson(machineToJson(*r.machine), "x.json");
    QVERIFY(back.ok());
    QCOMPARE(back.machine->actuators[5].maxVelocityMmPerS, 15.0);
}

void TestMachine::missingDynamicsAreDerived()
{
    json j = paperJson();
    j["actuators"].erase("maxVelocityMmPerS");
    j["actuators"].erase("maxAccelerationMmPerS2");
    j["actuators"].erase("maxJerkMmPerS3");
    const MachineLoadResult r = parseMachineJson(j.dump(), "derived.json");
    QVERIFY2(r.ok(), r.errorText().c_str());
    const ActuatorLimits d = deriveActuatorLimits(r.machine->drive, 490, 740);
    QCOMPARE(r.machine->actuators[3].maxVelocityMmPerS, d.maxVelocityMmPerS);
    QCOMPARE(r.machine->actuators[3].maxJerkMmPerS3, d.maxJerkMmPerS3);
    // Only some of the three: ambiguous, refused.
    j["actuators"]["maxVelocityMmPerS"] = 20.0;
    QVERIFY(hasError(parseMachineJson(j.dump(), "partial.json"), "give all three"));
}

void TestMachine::badFiles_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    auto row = [](const char *name, const json &j, const char *expected) {
        QTest::newRow(name) << QString::fromStdString(j.dump()) << QString::fromUtf8(expected);
    };
    auto edit = [](auto fn) {
        json j = paperJson();
        fn(j);
        return j;
    };
    QTest::newRow("empty") << QString() << QStringLiteral("not valid JSON");
    QTest::newRow("garbage") << QStringLiteral("\x01\x02hello") << QStringLiteral("not valid JSON");
    QTest::newRow("NaN literal") << QStringLiteral("{\"base\": NaN}")
                                 << QStringLiteral("not valid JSON");
    QTest::newRow("top-level array")
        << QStringLiteral("[1, 2]") << QStringLiteral("expected an object");
    row("wrong format", edit([](json &j) { j["format"] = "other"; }), "format: expected");
    row("version 2", edit([](json &j) { j["version"] = 2; }), "version: out of range");
    row("missing base", edit([](json &j) { j.erase("base"); }), "base: missing");
    row("missing stroke", edit([](json &j) { j["actuators"].erase("strokeMaxMm"); }),
        "actuators.strokeMaxMm: missing");
    row("missing motor", edit([](json &j) { j["drive"].erase("motor"); }), "drive.motor: missing");
    row("string radius", edit([](json &j) { j["base"]["radiusMm"] = "350"; }),
        "base.radiusMm: expected a number, got a string");
    row("five angles", edit([](json &j) { j["platform"]["anglesDeg"].erase(5); }),
        "platform.anglesDeg: expected an array of 6 numbers, got an array of 5");
    row("angle type", edit([](json &j) { j["platform"]["anglesDeg"][2] = true; }),
        "platform.anglesDeg[2]: expected a number, got a boolean");
    row("negative radius", edit([](json &j) { j["base"]["radiusMm"] = -5; }),
        "base.radiusMm: out of range");
    row("zero resistance", edit([](json &j) { j["drive"]["motor"]["resistanceOhm"] = 0; }),
        "drive.motor.resistanceOhm: out of range");
    row("negative supply", edit([](json &j) { j["drive"]["supplyVoltageV"] = -24; }),
        "drive.supplyVoltageV: out of range");
    row("stroke inverted", edit([](json &j) { j["actuators"]["strokeMinMm"] = 800; }),
        "strokeMinMm must be positive and below strokeMaxMm");
    row("offset vector short", edit([](json &j) {
            j["machineOffsetMm"] = {0, 0};
        }),
        "machineOffsetMm: expected an array of 3 numbers");
    row("huge offset", edit([](json &j) {
            j["toolOffsetMm"] = {0, 0, 1e300};
        }),
        "toolOffsetMm[2]: out of range");
    row("coincident joints",
        edit([](json &j) { j["base"]["anglesDeg"] = {80, 80, 200, 220, 320, 340}; }),
        "joints 1 and 2 are at the same place");
    row("collinear joints", edit([](json &j) {
            j["platform"]
                = json{{"jointsMm",
                        {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}, {40, 0, 0}, {50, 0, 0}}}};
        }),
        "lie on one line");
    row("home out of stroke", edit([](json &j) {
            j["home"]["positionMm"] = {0, 0, 100};
        }),
        "home pose needs actuator 1");
    row("control period zero", edit([](json &j) { j["control"]["controlPeriodS"] = 0; }),
        "control.controlPeriodS: out of range");
    row("substeps float", edit([](json &j) { j["control"]["plantSubsteps"] = 2.5; }),
        "control.plantSubsteps: expected an integer");
    row("feed-forward not bool", edit([](json &j) { j["control"]["rateFeedForward"] = 1; }),
        "control.rateFeedForward: expected true or false");
    row("actuators array of 5", edit([](json &j) {
            json a = j["actuators"];
            j["actuators"] = json::array({a, a, a, a, a});
        }),
        "an array of 5");
    row("sensor seed negative", edit([](json &j) { j["sensor"]["seed"] = -1; }),
        "sensor.seed: expected a non-negative integer");
    row("adc bits", edit([](json &j) { j["sensor"]["adcBits"] = 64; }),
        "sensor.adcBits: out of range");
    row("joint limit zero", edit([](json &j) { j["jointLimits"]["baseMaxDeg"] = 0; }),
        "jointLimits.baseMaxDeg: out of range");
    row("unknown profile", edit([](json &j) { j["profile"] = "perfect"; }),
        "profile: expected \"ideal\" or \"realistic\"");
    row("noise in LSB without ADC", edit([](json &j) { j["sensor"]["noiseLsb"] = 0.5; }),
        "sensor.noiseLsb needs sensor.adcBits");
    row("noise given twice", edit([](json &j) {
            j["sensor"]["adcBits"] = 10;
            j["sensor"]["noiseLsb"] = 0.5;
            j["sensor"]["noiseStdDevMm"] = 0.1;
        }),
        "give sensor.noiseStdDevMm or sensor.noiseLsb, not both");
    row("span below stroke", edit([](json &j) { j["sensor"]["spanMm"] = 200; }),
        "sensor.spanMm is shorter than actuator 1's stroke");
    row("static below Coulomb", edit([](json &j) {
            j["drive"]["coulombFrictionNm"] = 0.05;
            j["drive"]["staticFrictionNm"] = 0.01;
        }),
        "drive.staticFrictionNm must be 0");
    row("Stribeck speed zero", edit([](json &j) { j["drive"]["stribeckSpeedRadPerS"] = 0; }),
        "drive.stribeckSpeedRadPerS: out of range");
    row("backlash negative", edit([](json &j) { j["drive"]["backlashMm"] = -0.1; }),
        "drive.backlashMm: out of range");
    row("cut wider than the tool", edit([](json &j) {
            j["load"]["specificCuttingForceNPerMm2"] = 700;
            j["load"]["feedPerToothMm"] = 0.05;
            j["load"]["depthOfCutMm"] = 1;
            j["load"]["widthOfCutMm"] = 12;
            j["load"]["toolDiameterMm"] = 6;
        }),
        "load.widthOfCutMm must not exceed load.toolDiameterMm");
    row("cutting given twice", edit([](json &j) {
            j["load"]["specificCuttingForceNPerMm2"] = 700;
            j["load"]["feedPerToothMm"] = 0.05;
            j["load"]["depthOfCutMm"] = 1;
            j["load"]["widthOfCutMm"] = 3;
            j["load"]["cuttingForceN"] = {10, 0, 0};
        }),
        "give load.cuttingForceN or load.specificCuttingForceNPerMm2, not both");
    row("mass not a number", edit([](json &j) { j["load"]["massKg"] = "6"; }),
        "load.massKg: expected a number");
}

void TestMachine::badFiles()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const MachineLoadResult r = parseMachineJson(text.toStdString(), "bad.json");
    QVERIFY(!r.ok());
    QVERIFY2(
        hasError(r, expected.toStdString()),
        (std::string("wanted '") + expected.toStdString() + "' in:\n" + r.errorText()).c_str());
    // Every error names the file.
    for (const Diagnostic &d : r.diagnostics)
        QCOMPARE(d.file, std::string("bad.json"));
}

void TestMachine::syntaxErrorHasLineAndColumn()
{
    const std::string text = "{\n  \"format\": \"hexamill-machine\",\n  \"version\": 1,,\n}";
    const MachineLoadResult r = parseMachineJson(text, "syntax.json");
    QVERIFY(!r.ok());
    QCOMPARE(r.diagnostics.size(), std::size_t(1));
    QCOMPARE(r.diagnostics[0].line, 3u);
    QCOMPARE(r.diagnostics[0].column, 16u);
    QVERIFY(formatDiagnostic(r.diagnostics[0]).rfind("syntax.json:3:16: error:", 0) == 0);
}

void TestMachine::unknownKeyWarns()
{
    json j = paperJson();
    j["actuators"]["strokeMaxmm"] = 700; // a typo of strokeMaxMm
    const MachineLoadResult r = parseMachineJson(j.dump(), "typo.json");
    QVERIFY(r.ok());
    bool warned = false;
    for (const Diagnostic &d : r.diagnostics)
        warned = warned
                 || (d.severity == Severity::Warning
                     && d.message.find("actuators.strokeMaxmm: unknown key") != std::string::npos);
    QVERIFY(warned);
}

void TestMachine::saveIsAtomic()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath(QStringLiteral("m.json")).toStdString();
    MachineModel m = defaultMachine();
    m.name = "saved";
    QVERIFY(!saveMachineFile(path, m).has_value());
    const MachineLoadResult r = loadMachineFile(path);
    QVERIFY2(r.ok(), r.errorText().c_str());
    QCOMPARE(r.machine->name, std::string("saved"));
    // Only the file itself is left behind (no temporary files).
    int count = 0;
    for ([[maybe_unused]] const auto &e :
         std::filesystem::directory_iterator(dir.path().toStdString()))
        ++count;
    QCOMPARE(count, 1);
}

void TestMachine::saveFailureKeepsOldFile()
{
    QTemporaryDir dir;
    const std::string good = dir.filePath(QStringLiteral("m.json")).toStdString();
    QVERIFY(!saveMachineFile(good, defaultMachine()).has_value());
    const std::string before = test::readFile(good);
    // The folder of the target is a regular file: no temporary file can be created there.
    const std::string bad = good + "/inside.json";
    const auto error = saveMachineFile(bad, defaultMachine());
    QVERIFY(error.has_value());
    QVERIFY(!error->empty());
    QCOMPARE(test::readFile(good), before);
    // A missing file is reported, not crashed on.
    const MachineLoadResult missing
        = loadMachineFile(dir.filePath(QStringLiteral("none.json")).toStdString());
    QVERIFY(!missing.ok());
    QVERIFY(hasError(missing, "cannot open"));
}

QTEST_GUILESS_MAIN(TestMachine)
#include "tst_machine.moc"
