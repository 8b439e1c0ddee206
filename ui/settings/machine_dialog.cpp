#include "ui/settings/machine_dialog.h"

#include "hexamill/common/units.h"
#include "hexamill/control/tuning.h"
#include "hexamill/kinematics/machine_check.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cstring>
#include <functional>

namespace hexamill::ui {

namespace {

/// Where each numeric field lives in a MachineModel (degrees where the file has degrees).
struct Binding
{
    const char *name;
    std::function<double &(MachineModel &)> ref;
    bool degrees = false; ///< stored in radians, shown in degrees
};

void addGeometryBindings(std::vector<Binding> &b)
{
    b.push_back({"base.radiusMm", [](MachineModel &m) -> double & { return m.base.radiusMm; }});
    b.push_back({"base.zMm", [](MachineModel &m) -> double & { return m.base.zMm; }});
    b.push_back(
        {"platform.radiusMm", [](MachineModel &m) -> double & { return m.platform.radiusMm; }});
    b.push_back({"platform.zMm", [](MachineModel &m) -> double & { return m.platform.zMm; }});
    static const char *baseAngles[6] = {"base.angle1", "base.angle2", "base.angle3",
                                        "base.angle4", "base.angle5", "base.angle6"};
    static const char *platAngles[6] = {"platform.angle1", "platform.angle2", "platform.angle3",
                                        "platform.angle4", "platform.angle5", "platform.angle6"};
    for (int i = 0; i < 6; ++i) {
        b.push_back({baseAngles[i],
                     [i](MachineModel &m) -> double & { return m.base.anglesRad[i]; }, true});
        b.push_back({platAngles[i],
                     [i](MachineModel &m) -> double & { return m.platform.anglesRad[i]; }, true});
    }
    static const char *mo[3] = {"machineOffset.x", "machineOffset.y", "machineOffset.z"};
    static const char *to[3] = {"toolOffset.x", "toolOffset.y", "toolOffset.z"};
    static const char *hp[3] = {"home.x", "home.y", "home.z"};
    static const char *ha[3] = {"home.a", "home.b", "home.c"};
    for (int k = 0; k < 3; ++k) {
        b.push_back({mo[k], [k](MachineModel &m) -> double & { return m.machineOffset[k]; }});
        b.push_back({to[k], [k](MachineModel &m) -> double & { return m.toolOffset[k]; }});
        b.push_back({hp[k], [k](MachineModel &m) -> double & { return m.home.position[k]; }});
        b.push_back({ha[k], [k](MachineModel &m) -> double & { return m.home.angles[k]; }, true});
    }
}

void addActuatorBindings(std::vector<Binding> &b)
{
    b.push_back({"actuators.strokeMinMm",
                 [](MachineModel &m) -> double & { return m.actuators[0].strokeMinMm; }});
    b.push_back({"actuators.strokeMaxMm",
                 [](MachineModel &m) -> double & { return m.actuators[0].strokeMaxMm; }});
    b.push_back({"actuators.maxVelocityMmPerS",
                 [](MachineModel &m) -> double & { return m.actuators[0].maxVelocityMmPerS; }});
    b.push_back({"actuators.maxAccelerationMmPerS2", [](MachineModel &m) -> double & {
                     return m.actuators[0].maxAccelerationMmPerS2;
                 }});
    b.push_back({"actuators.maxJerkMmPerS3",
                 [](MachineModel &m) -> double & { return m.actuators[0].maxJerkMmPerS3; }});
}

void addDriveBindings(std::vector<Binding> &b)
{
    auto motor = [&b](const char *n, double MotorParameters::*p) {
        b.push_back({n, [p](MachineModel &m) -> double & { return m.drive.motor.*p; }});
    };
    motor("drive.motor.resistanceOhm", &MotorParameters::resistanceOhm);
    motor("drive.motor.inductanceH", &MotorParameters::inductanceH);
    motor("drive.motor.viscousFrictionNmsPerRad", &MotorParameters::viscousFrictionNmsPerRad);
    motor("drive.motor.inertiaKgM2", &MotorParameters::inertiaKgM2);
    motor("drive.motor.torqueConstantNmPerA", &MotorParameters::torqueConstantNmPerA);
    motor("drive.motor.backEmfConstantVsPerRad", &MotorParameters::backEmfConstantVsPerRad);
    b.push_back({"drive.screwLeadMmPerRad",
                 [](MachineModel &m) -> double & { return m.drive.screwLeadMmPerRad; }});
    b.push_back({"drive.supplyVoltageV",
                 [](MachineModel &m) -> double & { return m.drive.supplyVoltageV; }});
    b.push_back({"drive.coulombFrictionNm",
                 [](MachineModel &m) -> double & { return m.drive.coulombFrictionNm; }});
    b.push_back(
        {"drive.loadTorqueNm", [](MachineModel &m) -> double & { return m.drive.loadTorqueNm; }});
}

void addControlBindings(std::vector<Binding> &b)
{
    b.push_back({"sensor.offsetMm", [](MachineModel &m) -> double & { return m.sensor.offsetMm; }});
    b.push_back(
        {"sensor.gainError", [](MachineModel &m) -> double & { return m.sensor.gainError; }});
    b.push_back({"sensor.noiseStdDevMm",
                 [](MachineModel &m) -> double & { return m.sensor.noiseStdDevMm; }});
    auto ctl = [&b](const char *n, double ControllerParameters::*p) {
        b.push_back({n, [p](MachineModel &m) -> double & { return m.control.*p; }});
    };
    ctl("control.controlPeriodS", &ControllerParameters::controlPeriodS);
    ctl("control.lengthKp", &ControllerParameters::lengthKp);
    ctl("control.lengthKi", &ControllerParameters::lengthKi);
    ctl("control.rateKp", &ControllerParameters::rateKp);
    ctl("control.rateKi", &ControllerParameters::rateKi);
    ctl("control.followingErrorLimitMm", &ControllerParameters::followingErrorLimitMm);
}

void addFidelityBindings(std::vector<Binding> &b)
{
    auto sensor = [&b](const char *n, double SensorParameters::*p) {
        b.push_back({n, [p](MachineModel &m) -> double & { return m.sensor.*p; }});
    };
    sensor("sensor.spanMm", &SensorParameters::spanMm);
    sensor("sensor.noiseLsb", &SensorParameters::noiseLsb);
    sensor("sensor.antiAliasHz", &SensorParameters::antiAliasHz);
    sensor("sensor.rateFilterHz", &SensorParameters::rateFilterHz);
    auto drive = [&b](const char *n, double DriveParameters::*p) {
        b.push_back({n, [p](MachineModel &m) -> double & { return m.drive.*p; }});
    };
    drive("drive.staticFrictionNm", &DriveParameters::staticFrictionNm);
    drive("drive.stribeckSpeedRadPerS", &DriveParameters::stribeckSpeedRadPerS);
    drive("drive.screwViscousNmsPerRad", &DriveParameters::screwViscousNmsPerRad);
    drive("drive.backlashMm", &DriveParameters::backlashMm);
    drive("drive.currentLimitA", &DriveParameters::currentLimitA);
    b.push_back({"control.backlashCompensationMm",
                 [](MachineModel &m) -> double & { return m.control.backlashCompensationMm; }});
    auto load = [&b](const char *n, double LoadParameters::*p) {
        b.push_back({n, [p](MachineModel &m) -> double & { return m.load.*p; }});
    };
    load("load.massKg", &LoadParameters::massKg);
    load("load.gravityMPerS2", &LoadParameters::gravityMPerS2);
    load("load.specificCuttingForceNPerMm2", &LoadParameters::specificCuttingForceNPerMm2);
    load("load.feedPerToothMm", &LoadParameters::feedPerToothMm);
    load("load.depthOfCutMm", &LoadParameters::depthOfCutMm);
    load("load.widthOfCutMm", &LoadParameters::widthOfCutMm);
    load("load.toolDiameterMm", &LoadParameters::toolDiameterMm);
    const char *com[3] = {"load.centreOfMass.x", "load.centreOfMass.y", "load.centreOfMass.z"};
    const char *cut[3] = {"load.cuttingForce.x", "load.cuttingForce.y", "load.cuttingForce.z"};
    for (int k = 0; k < 3; ++k) {
        b.push_back(
            {com[k], [k](MachineModel &m) -> double & { return m.load.centreOfMassMm[k]; }});
        b.push_back({cut[k], [k](MachineModel &m) -> double & { return m.load.cuttingForceN[k]; }});
    }
}

void addCheckBindings(std::vector<Binding> &b)
{
    b.push_back({"jointLimits.baseMaxDeg",
                 [](MachineModel &m) -> double & { return m.jointLimits.baseMaxRad; }, true});
    b.push_back({"jointLimits.platformMaxDeg",
                 [](MachineModel &m) -> double & { return m.jointLimits.platformMaxRad; }, true});
    auto pl = [&b](const char *n, double PlannerParameters::*p) {
        b.push_back({n, [p](MachineModel &m) -> double & { return m.planner.*p; }});
    };
    pl("planner.rapidFeedMmPerMin", &PlannerParameters::rapidFeedMmPerMin);
    pl("planner.maxFeedMmPerMin", &PlannerParameters::maxFeedMmPerMin);
    pl("planner.blendToleranceMm", &PlannerParameters::blendToleranceMm);
    pl("planner.legDiameterMm", &PlannerParameters::legDiameterMm);
    pl("planner.minLegClearanceMm", &PlannerParameters::minLegClearanceMm);
    pl("planner.maxConditionNumber", &PlannerParameters::maxConditionNumber);
}

std::vector<Binding> makeBindings()
{
    std::vector<Binding> b;
    addGeometryBindings(b);
    addActuatorBindings(b);
    addDriveBindings(b);
    addControlBindings(b);
    addFidelityBindings(b);
    addCheckBindings(b);
    return b;
}

const std::vector<Binding> &bindings()
{
    static const std::vector<Binding> list = makeBindings();
    return list;
}

} // namespace

QDoubleSpinBox *MachineDialog::addField(const QString &name, double min, double max, int decimals,
                                        const QString &suffix)
{
    auto *s = new QDoubleSpinBox(this);
    s->setObjectName(name);
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setAccelerated(true);
    s->setKeyboardTracking(false);
    connect(s, &QDoubleSpinBox::valueChanged, this, &MachineDialog::revalidate);
    m_fields.emplace_back(name, s);
    return s;
}

QDoubleSpinBox *MachineDialog::field(const QString &name) const
{
    for (const auto &[n, s] : m_fields)
        if (n == name)
            return s;
    return nullptr;
}

namespace {

/// Units, like G-code words, are the same in every language.
const QString kMm = QStringLiteral(" mm");
const QString kDeg = QStringLiteral(" °");

/// A scrolling tab page of `tabs`; its layout.
QVBoxLayout *addPage(QTabWidget *tabs, const QString &title)
{
    auto *w = new QWidget;
    auto *scroll = new QScrollArea;
    scroll->setWidget(w);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    tabs->addTab(scroll, title);
    return new QVBoxLayout(w);
}

} // namespace

MachineDialog::MachineDialog(const MachineModel &machine, QWidget *parent)
    : QDialog(parent)
    , m_base(machine)
    , m_result(machine)
{
    setWindowTitle(tr("Machine settings"));
    auto *tabs = new QTabWidget(this);
    buildGeometryPage(addPage(tabs, tr("Geometry")), machine);
    buildActuatorsPage(addPage(tabs, tr("Actuators", "tab")));
    buildControlPage(addPage(tabs, tr("Control", "tab: controller and sensor")));
    buildFidelityPage(addPage(tabs, tr("Fidelity", "tab: sensor, friction, backlash, load")));
    buildChecksPage(addPage(tabs, tr("Checks", "tab: validation and planning limits")));

    m_problems = new QListWidget(this);
    m_problems->setMaximumHeight(90);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto *load = buttons->addButton(tr("Load…"), QDialogButtonBox::ActionRole);
    auto *save = buttons->addButton(tr("Save As…"), QDialogButtonBox::ActionRole);
    connect(load, &QPushButton::clicked, this, &MachineDialog::loadFile);
    connect(save, &QPushButton::clicked, this, &MachineDialog::saveFile);
    connect(buttons, &QDialogButtonBox::accepted, this, &MachineDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(tabs, 1);
    layout->addWidget(new QLabel(tr("Problems:"), this));
    layout->addWidget(m_problems);
    layout->addWidget(buttons);
    resize(720, 640);
    setFields(machine);
}

void MachineDialog::buildGeometryPage(QVBoxLayout *v, const MachineModel &machine)
{
    auto *nameBox = new QFormLayout;
    m_name = new QLineEdit(this);
    nameBox->addRow(tr("Name", "name of the machine"), m_name);
    v->addLayout(nameBox);
    for (const QString &body : {QStringLiteral("base"), QStringLiteral("platform")})
        v->addWidget(buildJointGroup(body, body == QLatin1String("base")
                                               ? machine.base.explicitPoints
                                               : machine.platform.explicitPoints));
    v->addWidget(buildOffsetsGroup());
    v->addStretch(1);
}

QGroupBox *MachineDialog::buildJointGroup(const QString &body, bool explicitPoints)
{
    auto *g = new QGroupBox(body == QLatin1String("base")
                                ? tr("Base joints (universal, in the base frame)")
                                : tr("Platform joints (spherical, in the platform frame)"),
                            this);
    auto *grid = new QGridLayout(g);
    grid->addWidget(new QLabel(tr("Radius"), g), 0, 0);
    grid->addWidget(addField(body + QStringLiteral(".radiusMm"), 0.001, 1e5, 3, kMm), 0, 1);
    grid->addWidget(new QLabel(tr("Height z", "z of the joint circle"), g), 0, 2);
    grid->addWidget(addField(body + QStringLiteral(".zMm"), -1e5, 1e5, 3, kMm), 0, 3);
    for (int i = 0; i < 6; ++i) {
        grid->addWidget(new QLabel(tr("Angle %1").arg(i + 1), g), 1 + i / 3, (i % 3) * 2);
        grid->addWidget(addField(body + QStringLiteral(".angle%1").arg(i + 1), -360, 360, 3, kDeg),
                        1 + i / 3, (i % 3) * 2 + 1);
    }
    if (explicitPoints) {
        g->setEnabled(false);
        g->setToolTip(tr("This machine gives the joints as explicit points; edit them in "
                         "the machine file."));
    }
    return g;
}

QGroupBox *MachineDialog::buildOffsetsGroup()
{
    auto *off = new QGroupBox(tr("Offsets and home"), this);
    auto *grid = new QGridLayout(off);
    const char *xyz[3] = {"x", "y", "z"};
    grid->addWidget(new QLabel(tr("Machine offset M (base origin)"), off), 0, 0);
    grid->addWidget(new QLabel(tr("Tool offset C (tip to platform)"), off), 1, 0);
    grid->addWidget(new QLabel(tr("Home position"), off), 2, 0);
    grid->addWidget(new QLabel(tr("Home orientation A B C"), off), 3, 0);
    for (int k = 0; k < 3; ++k) {
        grid->addWidget(addField(QStringLiteral("machineOffset.%1").arg(QLatin1String(xyz[k])),
                                 -1e5, 1e5, 3, kMm),
                        0, k + 1);
        grid->addWidget(
            addField(QStringLiteral("toolOffset.%1").arg(QLatin1String(xyz[k])), -1e5, 1e5, 3, kMm),
            1, k + 1);
        grid->addWidget(
            addField(QStringLiteral("home.%1").arg(QLatin1String(xyz[k])), -1e5, 1e5, 3, kMm), 2,
            k + 1);
    }
    const char *abc[3] = {"a", "b", "c"};
    for (int k = 0; k < 3; ++k)
        grid->addWidget(
            addField(QStringLiteral("home.%1").arg(QLatin1String(abc[k])), -90, 90, 3, kDeg), 3,
            k + 1);
    return off;
}

void MachineDialog::buildActuatorsPage(QVBoxLayout *v)
{
    auto *g = new QGroupBox(tr("Stroke and limits (all six actuators)"), this);
    auto *f = new QFormLayout(g);
    f->addRow(tr("Shortest length"),
              addField(QStringLiteral("actuators.strokeMinMm"), 0.001, 1e5, 3, kMm));
    f->addRow(tr("Longest length"),
              addField(QStringLiteral("actuators.strokeMaxMm"), 0.001, 1e5, 3, kMm));
    f->addRow(tr("Max speed"), addField(QStringLiteral("actuators.maxVelocityMmPerS"), 0.001, 1e6,
                                        3, QStringLiteral(" mm/s")));
    f->addRow(tr("Max acceleration"), addField(QStringLiteral("actuators.maxAccelerationMmPerS2"),
                                               0.001, 1e9, 1, QStringLiteral(" mm/s²")));
    f->addRow(tr("Max jerk"), addField(QStringLiteral("actuators.maxJerkMmPerS3"), 0.001, 1e12, 0,
                                       QStringLiteral(" mm/s³")));
    auto *derive = new QPushButton(tr("Derive limits from the drive"), g);
    connect(derive, &QPushButton::clicked, this, &MachineDialog::deriveLimits);
    m_derived = new QLabel(g);
    m_derived->setWordWrap(true);
    f->addRow(derive, m_derived);
    v->addWidget(g);
    auto *d = new QGroupBox(tr("DC motor (paper, Equation 17) and ball screw"), this);
    auto *df = new QFormLayout(d);
    df->addRow(tr("Armature resistance R_a"), addField(QStringLiteral("drive.motor.resistanceOhm"),
                                                       1e-6, 1e4, 4, QStringLiteral(" Ω")));
    df->addRow(tr("Armature inductance L_a"), addField(QStringLiteral("drive.motor.inductanceH"),
                                                       1e-9, 10, 6, QStringLiteral(" H")));
    df->addRow(tr("Viscous friction B_m"),
               addField(QStringLiteral("drive.motor.viscousFrictionNmsPerRad"), 0, 1e3, 6,
                        QStringLiteral(" N·m·s/rad")));
    df->addRow(tr("Rotor inertia J_m"), addField(QStringLiteral("drive.motor.inertiaKgM2"), 1e-9,
                                                 1e3, 7, QStringLiteral(" kg·m²")));
    df->addRow(tr("Torque constant K_t"),
               addField(QStringLiteral("drive.motor.torqueConstantNmPerA"), 1e-6, 1e3, 4,
                        QStringLiteral(" N·m/A")));
    df->addRow(tr("Back-EMF constant K_v"),
               addField(QStringLiteral("drive.motor.backEmfConstantVsPerRad"), 1e-6, 1e3, 4,
                        QStringLiteral(" V·s/rad")));
    df->addRow(tr("Screw lead r_bs"), addField(QStringLiteral("drive.screwLeadMmPerRad"), 1e-6, 1e3,
                                               5, QStringLiteral(" mm/rad")));
    df->addRow(tr("Supply voltage"), addField(QStringLiteral("drive.supplyVoltageV"), 0.001, 1e4, 2,
                                              QStringLiteral(" V")));
    df->addRow(tr("Dry friction"), addField(QStringLiteral("drive.coulombFrictionNm"), 0, 1e3, 4,
                                            QStringLiteral(" N·m")));
    df->addRow(tr("Load torque"), addField(QStringLiteral("drive.loadTorqueNm"), -1e3, 1e3, 4,
                                           QStringLiteral(" N·m")));
    v->addWidget(d);
    v->addStretch(1);
}

void MachineDialog::buildControlPage(QVBoxLayout *v)
{
    auto *g = new QGroupBox(tr("Cascade PI per actuator"), this);
    auto *f = new QFormLayout(g);
    f->addRow(tr("Control period"), addField(QStringLiteral("control.controlPeriodS"), 1e-5, 0.1, 5,
                                             QStringLiteral(" s")));
    m_substeps = new QSpinBox(g);
    m_substeps->setRange(1, 1000);
    f->addRow(tr("Plant steps per period"), m_substeps);
    f->addRow(tr("Length loop Kp"),
              addField(QStringLiteral("control.lengthKp"), 0, 1e6, 3, QStringLiteral(" 1/s")));
    f->addRow(tr("Length loop Ki"),
              addField(QStringLiteral("control.lengthKi"), 0, 1e9, 3, QStringLiteral(" 1/s²")));
    f->addRow(tr("Rate loop Kp"),
              addField(QStringLiteral("control.rateKp"), 0, 1e6, 4, QStringLiteral(" V·s/mm")));
    f->addRow(tr("Rate loop Ki"),
              addField(QStringLiteral("control.rateKi"), 0, 1e9, 3, QStringLiteral(" V/mm")));
    m_rateFF = new QCheckBox(tr("Feed forward the planned rate"), g);
    m_voltageFF = new QCheckBox(tr("Feed forward the drive's model voltage"), g);
    f->addRow(m_rateFF);
    f->addRow(m_voltageFF);
    f->addRow(tr("Following-error limit"),
              addField(QStringLiteral("control.followingErrorLimitMm"), 0.0001, 1e4, 4, kMm));
    auto *tune = new QPushButton(tr("Tune the gains for this drive"), g);
    tune->setToolTip(tr("Cascade design: the fastest loops with a gain margin of 2, damping "
                        "0.5 and at most 10 % overshoot"));
    connect(tune, &QPushButton::clicked, this, &MachineDialog::tuneGains);
    f->addRow(tune);
    v->addWidget(g);
    auto *s = new QGroupBox(tr("Linear potentiometer"), this);
    auto *sf = new QFormLayout(s);
    sf->addRow(tr("Offset", "sensor zero offset"),
               addField(QStringLiteral("sensor.offsetMm"), -1e3, 1e3, 4, kMm));
    sf->addRow(tr("Gain error"),
               addField(QStringLiteral("sensor.gainError"), -0.5, 0.5, 5, QString()));
    sf->addRow(tr("Noise (std. dev.)"),
               addField(QStringLiteral("sensor.noiseStdDevMm"), 0, 100, 5, kMm));
    m_adcBits = new QSpinBox(s);
    m_adcBits->setRange(0, 32);
    m_adcBits->setSpecialValueText(tr("ideal", "ADC resolution 0: no quantisation"));
    sf->addRow(tr("ADC resolution"), m_adcBits);
    v->addWidget(s);
    v->addStretch(1);
}

void MachineDialog::buildFidelityPage(QVBoxLayout *v)
{
    auto *p = new QHBoxLayout;
    m_profile = new QComboBox(this);
    m_profile->addItem(tr("ideal", "drive-fidelity profile"), QStringLiteral("ideal"));
    m_profile->addItem(tr("realistic", "drive-fidelity profile"), QStringLiteral("realistic"));
    auto *apply = new QPushButton(tr("Set all fields below to the profile"), this);
    connect(apply, &QPushButton::clicked, this, &MachineDialog::applyProfile);
    p->addWidget(new QLabel(tr("Profile"), this));
    p->addWidget(m_profile);
    p->addWidget(apply, 1);
    v->addLayout(p);
    const QString hz = QStringLiteral(" Hz"), nm = QStringLiteral(" N·m");
    auto *s = new QGroupBox(tr("Potentiometer and ADC"), this);
    auto *sf = new QFormLayout(s);
    sf->addRow(tr("Span on the ADC (0: the stroke)"),
               addField(QStringLiteral("sensor.spanMm"), 0, 1e5, 2, kMm));
    sf->addRow(tr("Noise in ADC steps"),
               addField(QStringLiteral("sensor.noiseLsb"), 0, 1e6, 3, QStringLiteral(" LSB")));
    sf->addRow(tr("Anti-alias filter (0: none)"),
               addField(QStringLiteral("sensor.antiAliasHz"), 0, 1e7, 1, hz));
    sf->addRow(tr("Rate filter (0: none)"),
               addField(QStringLiteral("sensor.rateFilterHz"), 0, 1e7, 1, hz));
    v->addWidget(s);
    auto *d = new QGroupBox(tr("Drive train"), this);
    auto *df = new QFormLayout(d);
    df->addRow(tr("Breakaway friction (0: none)"),
               addField(QStringLiteral("drive.staticFrictionNm"), 0, 1e3, 4, nm));
    df->addRow(tr("Stribeck speed"), addField(QStringLiteral("drive.stribeckSpeedRadPerS"), 1e-4,
                                              1e4, 4, QStringLiteral(" rad/s")));
    df->addRow(tr("Screw viscous friction"), addField(QStringLiteral("drive.screwViscousNmsPerRad"),
                                                      0, 1e3, 5, QStringLiteral(" N·m·s/rad")));
    df->addRow(tr("Nut backlash"), addField(QStringLiteral("drive.backlashMm"), 0, 10, 4, kMm));
    df->addRow(tr("Backlash compensation"),
               addField(QStringLiteral("control.backlashCompensationMm"), 0, 10, 4, kMm));
    df->addRow(tr("Current limit (0: none)"),
               addField(QStringLiteral("drive.currentLimitA"), 0, 1e4, 3, QStringLiteral(" A")));
    v->addWidget(d);
    v->addWidget(buildLoadGroup());
    v->addStretch(1);
}

QGroupBox *MachineDialog::buildLoadGroup()
{
    auto *g = new QGroupBox(tr("Load: weight and cutting force"), this);
    auto *f = new QFormLayout(g);
    f->addRow(tr("Platform and spindle mass"),
              addField(QStringLiteral("load.massKg"), 0, 1e5, 3, QStringLiteral(" kg")));
    f->addRow(tr("Gravity"),
              addField(QStringLiteral("load.gravityMPerS2"), 0, 100, 3, QStringLiteral(" m/s²")));
    auto vector = [this](const QString &prefix, double limit, const QString &unit) {
        auto *row = new QHBoxLayout;
        for (const char *axis : {"x", "y", "z"})
            row->addWidget(addField(prefix + QLatin1String(axis), -limit, limit, 2, unit));
        return row;
    };
    f->addRow(tr("Centre of mass (platform frame)"),
              vector(QStringLiteral("load.centreOfMass."), 1e5, kMm));
    f->addRow(tr("Constant cutting force"),
              vector(QStringLiteral("load.cuttingForce."), 1e6, QStringLiteral(" N")));
    f->addRow(tr("Specific cutting force k_c (0: constant)"),
              addField(QStringLiteral("load.specificCuttingForceNPerMm2"), 0, 1e5, 1,
                       QStringLiteral(" N/mm²")));
    f->addRow(tr("Feed per tooth"),
              addField(QStringLiteral("load.feedPerToothMm"), 0, 100, 4, kMm));
    f->addRow(tr("Depth of cut"), addField(QStringLiteral("load.depthOfCutMm"), 0, 1e3, 3, kMm));
    f->addRow(tr("Width of cut"), addField(QStringLiteral("load.widthOfCutMm"), 0, 1e3, 3, kMm));
    f->addRow(tr("Tool diameter"),
              addField(QStringLiteral("load.toolDiameterMm"), 0.001, 1e3, 3, kMm));
    m_teeth = new QSpinBox(g);
    m_teeth->setRange(1, 100);
    connect(m_teeth, &QSpinBox::valueChanged, this, &MachineDialog::revalidate);
    f->addRow(tr("Teeth"), m_teeth);
    return g;
}

void MachineDialog::applyProfile()
{
    // Only the profile's fields change; every other field keeps what was typed.
    FidelityProfile profile = FidelityProfile::Ideal;
    parseFidelityProfile(m_profile->currentData().toString().toStdString(), profile);
    MachineModel m = m_base;
    applyFidelityProfile(m, profile);
    std::vector<Binding> fidelity;
    addFidelityBindings(fidelity);
    for (const char *name : {"drive.coulombFrictionNm", "drive.loadTorqueNm", "sensor.offsetMm",
                             "sensor.gainError", "sensor.noiseStdDevMm"})
        for (const Binding &b : bindings())
            if (std::strcmp(b.name, name) == 0)
                fidelity.push_back(b);
    for (const Binding &b : fidelity)
        if (QDoubleSpinBox *spin = field(QLatin1String(b.name))) {
            const QSignalBlocker block(spin);
            spin->setValue(b.ref(m));
        }
    const QSignalBlocker blockBits(m_adcBits), blockTeeth(m_teeth);
    m_adcBits->setValue(m.sensor.adcBits);
    m_teeth->setValue(m.load.teeth);
    revalidate();
}

void MachineDialog::buildChecksPage(QVBoxLayout *v)
{
    auto *g = new QGroupBox(tr("Validation and planning"), this);
    auto *f = new QFormLayout(g);
    f->addRow(tr("Base joint limit"),
              addField(QStringLiteral("jointLimits.baseMaxDeg"), 0.1, 179.9, 2, kDeg));
    f->addRow(tr("Platform joint limit"),
              addField(QStringLiteral("jointLimits.platformMaxDeg"), 0.1, 179.9, 2, kDeg));
    f->addRow(tr("Rapid rate"), addField(QStringLiteral("planner.rapidFeedMmPerMin"), 0.001, 1e6, 1,
                                         QStringLiteral(" mm/min")));
    f->addRow(tr("Maximum feed"), addField(QStringLiteral("planner.maxFeedMmPerMin"), 0.001, 1e6, 1,
                                           QStringLiteral(" mm/min")));
    f->addRow(tr("Default G64 tolerance"),
              addField(QStringLiteral("planner.blendToleranceMm"), 0, 100, 4, kMm));
    f->addRow(tr("Leg diameter"),
              addField(QStringLiteral("planner.legDiameterMm"), 0, 1e3, 2, kMm));
    f->addRow(tr("Minimum leg gap"),
              addField(QStringLiteral("planner.minLegClearanceMm"), 0, 1e3, 2, kMm));
    f->addRow(tr("Max condition number"),
              addField(QStringLiteral("planner.maxConditionNumber"), 1.001, 1e12, 2, QString()));
    v->addWidget(g);
    v->addStretch(1);
}

void MachineDialog::setFields(const MachineModel &m)
{
    MachineModel copy = m;
    for (auto &[name, spin] : m_fields) {
        const QSignalBlocker block(spin);
        for (const Binding &b : bindings())
            if (name == QLatin1String(b.name)) {
                const double v = b.ref(copy);
                spin->setValue(b.degrees ? degreesOf(v) : v);
            }
    }
    m_name->setText(QString::fromStdString(m.name));
    m_substeps->setValue(m.control.plantSubsteps);
    m_adcBits->setValue(m.sensor.adcBits);
    m_teeth->setValue(m.load.teeth);
    m_profile->setCurrentIndex(m.profile == "realistic" ? 1 : 0);
    m_rateFF->setChecked(m.control.rateFeedForward);
    m_voltageFF->setChecked(m.control.voltageFeedForward);
    bool uniform = true;
    for (const ActuatorLimits &a : m.actuators)
        uniform = uniform && a.maxVelocityMmPerS == m.actuators[0].maxVelocityMmPerS
                  && a.strokeMinMm == m.actuators[0].strokeMinMm
                  && a.strokeMaxMm == m.actuators[0].strokeMaxMm;
    m_derived->setText(uniform ? QString()
                               : tr("The file gives per-actuator limits; the values here replace "
                                    "them for all six."));
    revalidate();
}

std::vector<Diagnostic> MachineDialog::check(MachineModel *out) const
{
    MachineModel m = m_base;
    m.name = m_name->text().toStdString();
    for (const auto &[name, spin] : m_fields)
        for (const Binding &b : bindings())
            if (name == QLatin1String(b.name))
                b.ref(m) = b.degrees ? degToRad(spin->value()) : spin->value();
    for (int i = 1; i < 6; ++i)
        m.actuators[i] = m.actuators[0];
    m.control.plantSubsteps = m_substeps->value();
    m.sensor.adcBits = m_adcBits->value();
    m.load.teeth = m_teeth->value();
    m.profile = m_profile->currentData().toString().toStdString();
    m.control.rateFeedForward = m_rateFF->isChecked();
    m.control.voltageFeedForward = m_voltageFF->isChecked();
    m.update();
    // The loader's checks, through the text: what cannot be saved and read back cannot be
    // applied either.
    const MachineLoadResult reread = parseMachineJson(machineToJson(m), "machine");
    if (out && reread.ok())
        *out = *reread.machine;
    std::vector<Diagnostic> problems;
    for (const Diagnostic &d : reread.diagnostics)
        if (d.severity == Severity::Error)
            problems.push_back(d);
    return problems;
}

void MachineDialog::revalidate()
{
    m_problems->clear();
    const std::vector<Diagnostic> problems = check(nullptr);
    for (const Diagnostic &d : problems)
        m_problems->addItem(QString::fromStdString(d.message));
    if (problems.empty())
        m_problems->addItem(tr("None: the machine is consistent."));
}

void MachineDialog::accept()
{
    MachineModel m;
    const std::vector<Diagnostic> problems = check(&m);
    if (!problems.empty()) {
        QMessageBox::warning(this, tr("Machine settings"),
                             tr("The machine cannot be used as it is:\n\n%1")
                                 .arg(QString::fromStdString(problems.front().message)));
        return;
    }
    m_result = m;
    QDialog::accept();
}

void MachineDialog::loadFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load machine file"), QString(),
                                                      tr("Machine files (*.json);;All files (*)"));
    if (path.isEmpty())
        return;
    const MachineLoadResult r = loadMachineFile(path.toStdString());
    if (!r.ok()) {
        // A bad file never replaces the machine being edited.
        QMessageBox::warning(
            this, tr("Load machine file"),
            tr("%1 cannot be used:\n\n%2").arg(path, QString::fromStdString(r.errorText())));
        return;
    }
    m_base = *r.machine;
    m_file = path;
    setFields(*r.machine);
}

void MachineDialog::saveFile()
{
    MachineModel m;
    const std::vector<Diagnostic> problems = check(&m);
    if (!problems.empty()) {
        QMessageBox::warning(this, tr("Save machine file"),
                             tr("Fix the machine first:\n\n%1")
                                 .arg(QString::fromStdString(problems.front().message)));
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Save machine file"), m_file,
                                                      tr("Machine files (*.json)"));
    if (path.isEmpty())
        return;
    if (const auto error = saveMachineFile(path.toStdString(), m)) {
        QMessageBox::warning(this, tr("Save machine file"),
                             tr("Saving failed; nothing was overwritten:\n\n%1")
                                 .arg(QString::fromStdString(*error)));
        return;
    }
    m_file = path;
}

void MachineDialog::deriveLimits()
{
    MachineModel m = m_base;
    check(&m);
    const ActuatorLimits d
        = deriveActuatorLimits(m.drive, m.actuators[0].strokeMinMm, m.actuators[0].strokeMaxMm);
    field(QStringLiteral("actuators.maxVelocityMmPerS"))->setValue(d.maxVelocityMmPerS);
    field(QStringLiteral("actuators.maxAccelerationMmPerS2"))->setValue(d.maxAccelerationMmPerS2);
    field(QStringLiteral("actuators.maxJerkMmPerS3"))->setValue(d.maxJerkMmPerS3);
    m_derived->setText(tr("80 % of the no-load speed (%1 mm/s), half the voltage headroom for "
                          "acceleration, full acceleration in 50 ms.")
                           .arg(noLoadLegSpeedMmPerS(m.drive), 0, 'f', 2));
}

void MachineDialog::tuneGains()
{
    MachineModel m = m_base;
    if (!check(&m).empty()) {
        QMessageBox::warning(this, tr("Tune", "message box title: tuning the gains"),
                             tr("Fix the machine first."));
        return;
    }
    const ControllerParameters k = control::tuneCascade(m);
    field(QStringLiteral("control.lengthKp"))->setValue(k.lengthKp);
    field(QStringLiteral("control.lengthKi"))->setValue(k.lengthKi);
    field(QStringLiteral("control.rateKp"))->setValue(k.rateKp);
    field(QStringLiteral("control.rateKi"))->setValue(k.rateKi);
}

} // namespace hexamill::ui
