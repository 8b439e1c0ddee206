// ChartsPanel's toolbar: the actuators shown, the time window, Follow and Fit all, the
// exports, and the status (samples held, the run's length).

#include "ui/charts/charts_panel_private.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <limits>

namespace hexamill::ui {

void ChartsPanel::Private::buildToolbar(QVBoxLayout *layout)
{
    auto *bar = new QHBoxLayout;
    bar->setContentsMargins(4, 0, 4, 0);
    bar->setSpacing(6);
    actuatorsLabel = new QLabel(q);
    bar->addWidget(actuatorsLabel);
    for (int a = 0; a < kActuators; ++a) {
        auto *check = new QCheckBox(QLocale().toString(a + 1), q);
        check->setObjectName(QStringLiteral("actuatorCheck%1").arg(a + 1));
        check->setIcon(swatch(actuatorColor(a)));
        check->setChecked(true);
        connect(check, &QCheckBox::toggled, this,
                [this, a](bool on) { q->setActuatorVisible(a, on); });
        checks[static_cast<std::size_t>(a)] = check;
        bar->addWidget(check);
    }
    bar->addSpacing(12);

    windowLabel = new QLabel(q);
    bar->addWidget(windowLabel);
    windowSpin = new QDoubleSpinBox(q);
    windowSpin->setObjectName(QStringLiteral("timeWindow"));
    windowSpin->setRange(0.1, 86400.0);
    windowSpin->setDecimals(1);
    windowSpin->setValue(windowS);
    windowSpin->setSuffix(QStringLiteral(" s"));
    windowSpin->setKeyboardTracking(false);
    windowLabel->setBuddy(windowSpin);
    connect(windowSpin, &QDoubleSpinBox::valueChanged, this,
            [this](double seconds) { q->setTimeWindowS(seconds); });
    bar->addWidget(windowSpin);

    followButton = new QToolButton(q);
    followButton->setObjectName(QStringLiteral("followButton"));
    followButton->setCheckable(true);
    connect(followButton, &QToolButton::toggled, this, [this](bool on) { q->setFollowing(on); });
    bar->addWidget(followButton);

    fitButton = new QToolButton(q);
    fitButton->setObjectName(QStringLiteral("fitAllButton"));
    connect(fitButton, &QToolButton::clicked, q, &ChartsPanel::fitAll);
    bar->addWidget(fitButton);
    bar->addSpacing(12);

    pngButton = new QToolButton(q);
    connect(pngButton, &QToolButton::clicked, this, &Private::exportPngInteractive);
    bar->addWidget(pngButton);
    csvButton = new QToolButton(q);
    connect(csvButton, &QToolButton::clicked, this, &Private::exportCsvInteractive);
    bar->addWidget(csvButton);

    bar->addStretch(1);
    status = new QLabel(q);
    status->setObjectName(QStringLiteral("chartStatus"));
    bar->addWidget(status);
    layout->addLayout(bar);
}

void ChartsPanel::Private::retranslateToolbar()
{
    actuatorsLabel->setText(ChartsPanel::tr("Actuators:"));
    for (int a = 0; a < kActuators; ++a)
        checks[static_cast<std::size_t>(a)]->setToolTip(
            ChartsPanel::tr("Show actuator %1").arg(a + 1));
    windowLabel->setText(ChartsPanel::tr("Window:", "width of the time axis while following"));
    windowSpin->setToolTip(ChartsPanel::tr("Time shown while following the newest samples"));
    followButton->setText(ChartsPanel::tr("Follow", "scroll with the newest samples"));
    followButton->setToolTip(ChartsPanel::tr("Scroll with the newest samples"));
    fitButton->setText(ChartsPanel::tr("Fit all"));
    fitButton->setToolTip(
        ChartsPanel::tr("Show the whole run (double-click in a chart does the same)"));
    pngButton->setText(ChartsPanel::tr("Export PNG…"));
    pngButton->setToolTip(ChartsPanel::tr("Save the current tab as a PNG image"));
    csvButton->setText(ChartsPanel::tr("Export CSV…"));
    csvButton->setToolTip(ChartsPanel::tr("Save every sample of the run as CSV"));
    status->setToolTip(
        ChartsPanel::tr("Wheel: zoom time. Ctrl+wheel, or wheel over the value axis: zoom values.\n"
                        "Drag: pan time. Ctrl+drag, or drag on the value axis: pan values.\n"
                        "Double-click: fit all."));
    updateStatus();
}

void ChartsPanel::Private::updateStatus()
{
    const double duration = history.empty() ? 0.0 : history.lastTime() - history.firstTime();
    const QLocale locale;
    const int samples
        = static_cast<int>(std::min<std::size_t>(history.size(), std::numeric_limits<int>::max()));
    const QString text = ChartsPanel::tr("%Ln sample(s) · %1 s", "chart status", samples)
                             .arg(locale.toString(duration, 'f', 1));
    if (status->text() != text)
        status->setText(text);
}

void ChartsPanel::Private::updateFollowButton()
{
    const QSignalBlocker blocker(followButton);
    followButton->setChecked(following);
}

void ChartsPanel::Private::exportPngInteractive()
{
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
    const QString name = tabWidget->tabText(tabWidget->currentIndex()).remove(QLatin1Char('&'));
    const QString path
        = QFileDialog::getSaveFileName(q, ChartsPanel::tr("Export chart as PNG"),
                                       dir + QLatin1Char('/') + name + QStringLiteral(".png"),
                                       ChartsPanel::tr("PNG images (*.png)"));
    if (!path.isEmpty() && !q->exportPng(path))
        QMessageBox::warning(q, ChartsPanel::tr("Export PNG"),
                             ChartsPanel::tr("Could not write %1.").arg(path));
}

void ChartsPanel::Private::exportCsvInteractive()
{
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    const QString path = QFileDialog::getSaveFileName(q, ChartsPanel::tr("Export run as CSV"),
                                                      dir + QStringLiteral("/run.csv"),
                                                      ChartsPanel::tr("CSV files (*.csv)"));
    if (!path.isEmpty() && !q->exportCsv(path))
        QMessageBox::warning(q, ChartsPanel::tr("Export CSV"),
                             ChartsPanel::tr("Could not write %1: %2").arg(path, lastError));
}

} // namespace hexamill::ui
