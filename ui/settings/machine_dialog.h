#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/machine/machine_model.h"

#include <QDialog>

#include <array>
#include <vector>

class QDoubleSpinBox;
class QSpinBox;
class QCheckBox;
class QComboBox;
class QLineEdit;
class QListWidget;
class QLabel;
class QGroupBox;
class QVBoxLayout;

namespace hexamill::ui {

/// View and edit a machine: geometry, offsets M and C, home, stroke and actuator limits, motor
/// and ball screw, supply, sensor, controller gains, the drive-fidelity model (sensor chain,
/// friction, backlash, current limit, load) with its profiles, joint limits and planner
/// settings. Every
/// field is range-checked as the machine file loader does, and the whole machine is checked
/// (geometry degenerate, home out of stroke, singular Jacobian) before it can be applied; a
/// machine that fails never replaces the one in use. Load and save machine files (atomically).
class MachineDialog : public QDialog
{
    Q_OBJECT

public:
    explicit MachineDialog(const MachineModel &machine, QWidget *parent = nullptr);

    /// The edited machine (valid after accept()).
    MachineModel machine() const { return m_result; }
    /// The file the machine was loaded from or saved to in the dialog (empty: none).
    QString machineFile() const { return m_file; }

    /// Builds a machine from the fields and checks it; the problems, if any.
    std::vector<Diagnostic> check(MachineModel *out) const;
    /// For tests: a named field ("base.radiusMm", "actuators.strokeMinMm", ...).
    QDoubleSpinBox *field(const QString &name) const;

public slots:
    void accept() override;

private:
    // The tabs, in their order (fields are created in the order of the tabs).
    void buildGeometryPage(QVBoxLayout *page, const MachineModel &machine);
    /// The joints of the base or the platform (`body`); disabled for explicit joint points.
    QGroupBox *buildJointGroup(const QString &body, bool explicitPoints);
    QGroupBox *buildOffsetsGroup();
    void buildActuatorsPage(QVBoxLayout *page);
    void buildControlPage(QVBoxLayout *page);
    void buildFidelityPage(QVBoxLayout *page);
    QGroupBox *buildLoadGroup();
    void buildChecksPage(QVBoxLayout *page);
    /// Sets the drive-fidelity fields to the chosen profile's values.
    void applyProfile();
    void setFields(const MachineModel &machine);
    void loadFile();
    void saveFile();
    void deriveLimits();
    void tuneGains();
    void revalidate();
    QDoubleSpinBox *addField(const QString &name, double min, double max, int decimals,
                             const QString &suffix);

    MachineModel
        m_base; ///< fields not shown (explicit joints, per-actuator overrides) come from it
    MachineModel m_result;
    QString m_file;
    QLineEdit *m_name = nullptr;
    std::vector<std::pair<QString, QDoubleSpinBox *>> m_fields;
    QSpinBox *m_substeps = nullptr;
    QSpinBox *m_adcBits = nullptr;
    QSpinBox *m_teeth = nullptr;
    QComboBox *m_profile = nullptr;
    QCheckBox *m_rateFF = nullptr, *m_voltageFF = nullptr;
    QListWidget *m_problems = nullptr;
    QLabel *m_derived = nullptr;
};

} // namespace hexamill::ui
