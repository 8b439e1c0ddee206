// The headless command line: output formats and exit codes are an interface (ARCHITECTURE.md §6).

#include "cli/cli.h"
#include "hexamill/machine/machine_io.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <sstream>

using namespace hexamill;

namespace {

struct Run
{
    int code;
    std::string out;
    std::string err;
};

Run runCli(std::vector<std::string> args)
{
    std::ostringstream out, err;
    const int code = cli::run(args, out, err);
    return {code, out.str(), err.str()};
}

} // namespace

class TestCli : public QObject
{
    Q_OBJECT

private slots:
    void ikHome();
    void ikOutOfStroke();
    void ikUsage_data();
    void ikUsage();
    void fkInvertsIk();
    void fkWithGuess();
    void fkNoConvergence();
    void machineOption();
    void helpAndVersion();
    void binaryExitCodes();
    void simulateBudget();
    void subroutinePath();
};

void TestCli::ikHome()
{
    const Run r = runCli({"ik", "0", "0", "500", "0", "0", "0"});
    QCOMPARE(r.code, 0);
    QCOMPARE(r.out, std::string("500.169878 500.169878 500.169878 500.169878 500.169878 "
                                "500.169878\n"));
    QVERIFY(r.err.empty());
}

void TestCli::ikOutOfStroke()
{
    // The paper program's Z200: 300 mm below home is beyond the 740 mm stroke.
    const Run r = runCli({"ik", "0", "0", "200", "0", "0", "0"});
    QCOMPARE(r.code, 1);
    QCOMPARE(std::count(r.out.begin(), r.out.end(), ' '), 5); // still prints six lengths
    QVERIFY(r.err.find("actuator 1 needs") != std::string::npos);
    QVERIFY(r.err.find("outside its stroke [490.000, 740.000]") != std::string::npos);
}

void TestCli::ikUsage_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::newRow("too few") << QStringList{QStringLiteral("ik"), QStringLiteral("0")};
    QTest::newRow("too many") << QStringList{
        QStringLiteral("ik"), QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("500"),
        QStringLiteral("0"),  QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("1")};
    QTest::newRow("not a number") << QStringList{
        QStringLiteral("ik"), QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("5x0"),
        QStringLiteral("0"),  QStringLiteral("0"), QStringLiteral("0")};
    QTest::newRow("nan") << QStringList{
        QStringLiteral("ik"), QStringLiteral("nan"), QStringLiteral("0"), QStringLiteral("500"),
        QStringLiteral("0"),  QStringLiteral("0"),   QStringLiteral("0")};
    QTest::newRow("unknown option") << QStringList{
        QStringLiteral("ik"), QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("500"),
        QStringLiteral("0"),  QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("--fast")};
    QTest::newRow("machine without file")
        << QStringList{QStringLiteral("ik"),  QStringLiteral("0"),        QStringLiteral("0"),
                       QStringLiteral("500"), QStringLiteral("0"),        QStringLiteral("0"),
                       QStringLiteral("0"),   QStringLiteral("--machine")};
    QTest::newRow("unknown command") << QStringList{QStringLiteral("frobnicate")};
}

void TestCli::ikUsage()
{
    QFETCH(QStringList, args);
    std::vector<std::string> v;
    for (const QString &a : args)
        v.push_back(a.toStdString());
    const Run r = runCli(v);
    QCOMPARE(r.code, 2);
    QVERIFY(r.out.empty());
    QVERIFY(!r.err.empty());
}

void TestCli::fkInvertsIk()
{
    const Run ik = runCli({"ik", "12.5", "-30", "420", "5", "-7.5", "10"});
    QCOMPARE(ik.code, 0);
    std::istringstream lengths(ik.out);
    std::vector<std::string> args{"fk"};
    std::string l;
    while (lengths >> l)
        args.push_back(l);
    QCOMPARE(args.size(), std::size_t(7));
    const Run fk = runCli(args);
    QCOMPARE(fk.code, 0);
    // 6-decimal lengths carry ~5e-7 mm of rounding: the pose comes back to that precision.
    std::istringstream pose(fk.out);
    double v[6];
    for (double &x : v)
        pose >> x;
    const double want[6] = {12.5, -30, 420, 5, -7.5, 10};
    for (int i = 0; i < 6; ++i)
        QVERIFY2(std::abs(v[i] - want[i]) < 1e-4, fk.out.c_str());
}

void TestCli::fkWithGuess()
{
    const Run fk = runCli({"fk", "500.169878", "500.169878", "500.169878", "500.169878",
                           "500.169878", "500.169878", "--guess", "1", "1", "490", "1", "1", "1"});
    QCOMPARE(fk.code, 0);
    QCOMPARE(fk.out, std::string("0.000000 0.000000 500.000000 0.000000 0.000000 0.000000\n"));
    const Run bad = runCli({"fk", "500", "500", "500", "500", "500", "500", "--guess", "1", "2"});
    QCOMPARE(bad.code, 2);
}

void TestCli::fkNoConvergence()
{
    const Run r = runCli({"fk", "10", "10", "10", "10", "10", "10"});
    QCOMPARE(r.code, 1);
    QVERIFY(r.out.empty());
    QVERIFY(r.err.find("no solution") != std::string::npos);
}

void TestCli::machineOption()
{
    QTemporaryDir dir;
    MachineModel m = defaultMachine();
    m.toolOffset.z() = 170;    // 20 mm longer tool: legs shorter at the same tool tip...
    m.home.position.z() = 480; // ...so home moves down with it (else it is out of stroke)
    const std::string path = dir.filePath(QStringLiteral("long-tool.json")).toStdString();
    QVERIFY(!saveMachineFile(path, m).has_value());
    const Run r = runCli({"ik", "0", "0", "480", "0", "0", "0", "--machine", path});
    QCOMPARE(r.code, 0);
    QCOMPARE(r.out.substr(0, 10), std::string("500.169878"));

    const std::string broken = dir.filePath(QStringLiteral("broken.json")).toStdString();
    {
        std::ofstream f(broken);
        f << "{ \"format\": ";
    }
    const Run b = runCli({"ik", "0", "0", "500", "0", "0", "0", "--machine", broken});
    QCOMPARE(b.code, 2);
    QVERIFY(b.err.find("broken.json:1:") != std::string::npos);
    const Run missing = runCli({"ik", "0", "0", "500", "0", "0", "0", "--machine", "/nonexistent"});
    QCOMPARE(missing.code, 2);
}

void TestCli::helpAndVersion()
{
    const Run h = runCli({"--help"});
    QCOMPARE(h.code, 0);
    for (const char *cmd : {"ik", "fk", "validate", "simulate", "workspace", "export-linuxcnc"})
        QVERIFY(h.out.find(std::string("hexamill ") + cmd) != std::string::npos);
    const Run v = runCli({"--version"});
    QCOMPARE(v.code, 0);
    QVERIFY(v.out.rfind("hexamill ", 0) == 0);
    QVERIFY(cli::isHeadlessInvocation({"ik"}));
    QVERIFY(cli::isHeadlessInvocation({"export-linuxcnc"}));
    QVERIFY(!cli::isHeadlessInvocation({"program.nc"}));
    QVERIFY(!cli::isHeadlessInvocation({}));
}

void TestCli::binaryExitCodes()
{
    // The real binary, as scripts call it (no display needed for subcommands).
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(HEXAMILL_BINARY),
            {QStringLiteral("ik"), QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("500"),
             QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("0")});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 0);
    QCOMPARE(p.readAllStandardOutput(), QByteArray("500.169878 500.169878 500.169878 500.169878 "
                                                   "500.169878 500.169878\n"));
    p.start(QStringLiteral(HEXAMILL_BINARY), {QStringLiteral("ik"), QStringLiteral("1")});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 2);
    p.start(QStringLiteral(HEXAMILL_BINARY), {QStringLiteral("--version")});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 0);
    QVERIFY(p.readAllStandardOutput().startsWith("hexamill "));
    // The GUI without a display: a message and the usage exit code, not Qt's abort.
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(HEXAMILL_BINARY), {QStringLiteral("help")});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QCOMPARE(p.exitCode(), 2);
    const QByteArray err = p.readAllStandardError();
    // (A build without the GUI, as the sanitizer builds, says that instead.)
    QVERIFY2(err.contains("there is no display") || err.contains("this build has no GUI"),
             err.constData());
}

void TestCli::subroutinePath()
{
    // file_sub.ngc calls o<fs_rect> ... from tests/data/ngc/sub: found only with the path.
    const std::string dir = HEXAMILL_SOURCE_DIR "/tests/data/ngc";
    const std::string file = dir + "/file_sub.ngc";
    for (const char *command : {"validate", "interpret"}) {
        const Run without = runCli({command, file});
        QCOMPARE(without.code, 1);
        QVERIFY2(without.out.find("gcode.o-word") != std::string::npos
                     || without.err.find("gcode.o-word") != std::string::npos,
                 command);
        const Run with
            = runCli({command, file, "--subroutine-path", "/nonexistent:" + dir + "/sub"});
        QVERIFY2(with.out.find("gcode.o-word") == std::string::npos
                     && with.err.find("gcode.o-word") == std::string::npos,
                 (with.out + with.err).c_str());
    }
    QCOMPARE(runCli({"validate", file, "--subroutine-path"}).code, 2);
}

void TestCli::simulateBudget()
{
    const std::string file = HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc";
    const Run r = runCli({"simulate", file, "--profile", "realistic", "--budget", "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
    QCOMPARE(root.value(QStringLiteral("format")).toString(), QStringLiteral("hexamill-budget"));
    QCOMPARE(root.value(QStringLiteral("profile")).toString(), QStringLiteral("realistic"));
    const QJsonArray rows = root.value(QStringLiteral("rows")).toArray();
    QStringList effects;
    for (const QJsonValue &row : rows)
        effects << row.toObject().value(QStringLiteral("effect")).toString();
    QCOMPARE(effects.mid(0, 3), (QStringList{QStringLiteral("none (ideal)"), QStringLiteral("all"),
                                             QStringLiteral("quantisation")}));
    QVERIFY(effects.contains(QStringLiteral("backlash")));
    QVERIFY(effects.contains(QStringLiteral("cutting")));
    const QJsonObject ideal = rows[0].toObject(), all = rows[1].toObject();
    QVERIFY(ideal.value(QStringLiteral("maxTipErrorMm")).toDouble() < 0.01);
    QVERIFY(all.value(QStringLiteral("maxTipErrorMm")).toDouble() > 0.05);
    QVERIFY(all.value(QStringLiteral("worstLine")).toInt() > 0);
    // The text form: one row per run, and the ideal machine says there is nothing to budget.
    const Run t = runCli({"simulate", file, "--budget"});
    QCOMPARE(t.code, 0);
    QVERIFY(t.out.find("worst line") != std::string::npos);
    QVERIFY(t.out.find("no effect is on") != std::string::npos);
    QCOMPARE(runCli({"simulate", file, "--profile", "perfect"}).code, 2);
    QCOMPARE(runCli({"simulate", file, "--budget", "--csv", "x.csv"}).code, 2);
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
