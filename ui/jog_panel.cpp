#include "ui/jog_panel.h"

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTextEdit>

#include <algorithm>

namespace hexamill::ui {

namespace {

constexpr std::array<double, 4> kLinearSteps{0.01, 0.1, 1.0, 10.0}; // [mm]
constexpr std::array<double, 3> kAngularSteps{0.1, 1.0, 5.0};       // [deg]
const char *const kAxisNames[6] = {"X", "Y", "Z", "A", "B", "C"};

/// Where typing or arrow keys mean something else: the keys are left to the widget.
bool takesKeys(const QWidget *w)
{
    for (; w; w = w->parentWidget())
        if (qobject_cast<const QLineEdit *>(w) || qobject_cast<const QPlainTextEdit *>(w)
            || qobject_cast<const QTextEdit *>(w) || qobject_cast<const QAbstractSpinBox *>(w)
            || qobject_cast<const QAbstractItemView *>(w) || qobject_cast<const QComboBox *>(w))
            return true;
    return false;
}

void fillSteps(QComboBox *box, const double *steps, std::size_t n, const QString &unit)
{
    box->clear();
    box->addItem(JogPanel::tr("Continuous", "jog mode"), 0.0);
    for (std::size_t i = 0; i < n; ++i)
        box->addItem(QStringLiteral("%1 %2").arg(QLocale().toString(steps[i]), unit), steps[i]);
}

} // namespace

JogPanel::JogPanel(QWidget *parent)
    : QWidget(parent)
    , m_linear(new QComboBox(this))
    , m_angular(new QComboBox(this))
    , m_linearSpeed(new QDoubleSpinBox(this))
    , m_angularSpeed(new QDoubleSpinBox(this))
    , m_home(new QPushButton(this))
    , m_homed(new QLabel(this))
    , m_linearLabel(new QLabel(this))
    , m_angularLabel(new QLabel(this))
    , m_speedLabel(new QLabel(this))
    , m_keysHint(new QLabel(this))
{
    setObjectName(QStringLiteral("JogPanel"));
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(4, 4, 4, 4);
    for (int axis = 0; axis < 6; ++axis) {
        for (int s = 0; s < 2; ++s) {
            const int sign = s ? 1 : -1;
            auto *b = new QPushButton(
                QStringLiteral("%1%2").arg(QLatin1String(kAxisNames[axis]),
                                           sign > 0 ? QStringLiteral("+") : QStringLiteral("−")),
                this);
            b->setObjectName(QStringLiteral("jog%1%2").arg(QLatin1String(kAxisNames[axis]),
                                                           sign > 0 ? QStringLiteral("Plus")
                                                                    : QStringLiteral("Minus")));
            b->setFocusPolicy(Qt::NoFocus);
            b->setAutoRepeat(false);
            b->setMinimumWidth(44);
            connect(b, &QPushButton::pressed, this, [this, axis, sign] {
                if (m_available)
                    emit jogPressed(axis, sign);
            });
            connect(b, &QPushButton::released, this, [this, axis] { emit jogReleased(axis); });
            m_buttons[std::size_t(axis * 2 + s)] = b;
            // X Y Z in the first three columns, A B C beside them.
            grid->addWidget(b, axis % 3, (axis / 3) * 2 + s);
        }
    }
    m_linearSpeed->setRange(1.0, 3000.0);
    m_linearSpeed->setDecimals(0);
    m_linearSpeed->setValue(600.0);
    m_linearSpeed->setSuffix(QStringLiteral(" mm/min"));
    m_angularSpeed->setRange(1.0, 3000.0);
    m_angularSpeed->setDecimals(0);
    m_angularSpeed->setValue(600.0);
    m_angularSpeed->setSuffix(QStringLiteral(" °/min"));
    m_linear->setObjectName(QStringLiteral("jogLinearIncrement"));
    m_angular->setObjectName(QStringLiteral("jogAngularIncrement"));
    m_keysHint->setWordWrap(true);
    m_keysHint->setStyleSheet(QStringLiteral("color:palette(mid)"));
    grid->addWidget(m_linearLabel, 3, 0, 1, 2);
    grid->addWidget(m_linear, 3, 2, 1, 2);
    grid->addWidget(m_angularLabel, 4, 0, 1, 2);
    grid->addWidget(m_angular, 4, 2, 1, 2);
    grid->addWidget(m_speedLabel, 5, 0, 1, 2);
    auto *speeds = new QHBoxLayout;
    speeds->addWidget(m_linearSpeed);
    speeds->addWidget(m_angularSpeed);
    grid->addLayout(speeds, 5, 2, 1, 2);
    grid->addWidget(m_home, 6, 0, 1, 2);
    grid->addWidget(m_homed, 6, 2, 1, 2);
    grid->addWidget(m_keysHint, 7, 0, 1, 4);
    grid->setRowStretch(8, 1);
    connect(m_home, &QPushButton::clicked, this, &JogPanel::homeRequested);
    connect(m_linearSpeed, &QDoubleSpinBox::valueChanged, this, &JogPanel::speedChanged);
    connect(m_angularSpeed, &QDoubleSpinBox::valueChanged, this, &JogPanel::speedChanged);
    retranslate();
    m_linear->setCurrentIndex(3);  // 1 mm
    m_angular->setCurrentIndex(2); // 1°
}

void JogPanel::retranslate()
{
    const int linear = m_linear->currentIndex(), angular = m_angular->currentIndex();
    fillSteps(m_linear, kLinearSteps.data(), kLinearSteps.size(), QStringLiteral("mm"));
    fillSteps(m_angular, kAngularSteps.data(), kAngularSteps.size(), QStringLiteral("°"));
    m_linear->setCurrentIndex(std::max(0, linear));
    m_angular->setCurrentIndex(std::max(0, angular));
    applyContinuous();
    m_linearLabel->setText(tr("X Y Z step", "jog increment of the linear axes"));
    m_angularLabel->setText(tr("A B C step", "jog increment of the rotary axes"));
    m_speedLabel->setText(tr("Jog speed"));
    m_home->setText(tr("Home all"));
    m_home->setToolTip(tr("Move every axis to the machine's home position (Ctrl+Home)"));
    m_keysHint->setText(
        tr("Keys (when the editor and the MDI line do not have the focus): ←/→ X, ↓/↑ Y, "
           "PgDn/PgUp Z, [ ] A, ; ' B, , . C; I step, C continuous, Ctrl+Home Home all."));
    for (int axis = 0; axis < 6; ++axis)
        for (int s = 0; s < 2; ++s)
            m_buttons[std::size_t(axis * 2 + s)]->setToolTip(
                tr("Jog %1 %2: held for continuous, one step per press otherwise")
                    .arg(QLatin1String(kAxisNames[axis]),
                         s ? tr("positive", "jog direction") : tr("negative", "jog direction")));
    setHomed(m_isHomed);
}

void JogPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

double JogPanel::increment(int axis) const
{
    const QComboBox *box = axis >= 3 ? m_angular : m_linear;
    return box->currentData().toDouble();
}

void JogPanel::setLinearIncrement(double mm)
{
    const int i = m_linear->findData(mm);
    if (i >= 0)
        m_linear->setCurrentIndex(i);
}

void JogPanel::setAngularIncrement(double deg)
{
    const int i = m_angular->findData(deg);
    if (i >= 0)
        m_angular->setCurrentIndex(i);
}

double JogPanel::linearSpeed() const
{
    return m_linearSpeed->value();
}

double JogPanel::angularSpeed() const
{
    return m_angularSpeed->value();
}

QPushButton *JogPanel::button(int axis, int sign) const
{
    return m_buttons[std::size_t(axis * 2 + (sign > 0 ? 1 : 0))];
}

void JogPanel::setAvailable(bool available, const QString &reason)
{
    m_available = available;
    for (QPushButton *b : m_buttons)
        b->setEnabled(available || b->isDown());
    m_home->setEnabled(available);
    setToolTip(available ? QString() : reason);
}

void JogPanel::setHomeAvailable(bool available, const QString &reason)
{
    m_home->setEnabled(available);
    m_home->setToolTip(available ? tr("Move every axis to the machine's home position (Ctrl+Home)")
                                 : reason);
}

void JogPanel::setContinuousAllowed(bool allowed, const QString &reason)
{
    m_continuousAllowed = allowed;
    m_continuousReason = reason;
    applyContinuous();
}

void JogPanel::applyContinuous()
{
    for (QComboBox *box : {m_linear, m_angular}) {
        auto *model = qobject_cast<QStandardItemModel *>(box->model());
        if (QStandardItem *item = model ? model->item(0) : nullptr) {
            item->setEnabled(m_continuousAllowed);
            item->setToolTip(m_continuousAllowed ? QString() : m_continuousReason);
        }
        box->setToolTip(m_continuousAllowed ? QString() : m_continuousReason);
        if (!m_continuousAllowed && box->currentIndex() == 0)
            box->setCurrentIndex(1);
    }
}

void JogPanel::setHomed(bool homed)
{
    m_isHomed = homed;
    m_homed->setText(homed ? tr("Homed") : tr("<b style='color:#b07000'>NOT HOMED</b>"));
}

QString JogPanel::homedText() const
{
    return m_homed->text();
}

void JogPanel::attachKeys(QWidget *window)
{
    m_window = window;
    qApp->installEventFilter(this);
}

int JogPanel::axisForKey(int key, int *sign)
{
    struct KeyJog
    {
        int key, axis, sign;
    };
    static constexpr KeyJog kKeys[] = {
        {Qt::Key_Left, 0, -1},        {Qt::Key_Right, 0, 1},        {Qt::Key_Down, 1, -1},
        {Qt::Key_Up, 1, 1},           {Qt::Key_PageDown, 2, -1},    {Qt::Key_PageUp, 2, 1},
        {Qt::Key_BracketLeft, 3, -1}, {Qt::Key_BracketRight, 3, 1}, {Qt::Key_Semicolon, 4, -1},
        {Qt::Key_Apostrophe, 4, 1},   {Qt::Key_Comma, 5, -1},       {Qt::Key_Period, 5, 1},
    };
    for (const KeyJog &k : kKeys)
        if (k.key == key) {
            *sign = k.sign;
            return k.axis;
        }
    return -1;
}

bool JogPanel::keysActive() const
{
    if (!m_window || !isVisibleTo(m_window) || QApplication::activeWindow() != m_window
        || QApplication::activePopupWidget() || QApplication::activeModalWidget())
        return false;
    const QWidget *focus = QApplication::focusWidget();
    for (const QPointer<QWidget> &w : m_excluded)
        if (w && focus && (focus == w || w->isAncestorOf(focus)))
            return false;
    return !takesKeys(focus);
}

bool JogPanel::handleKey(QKeyEvent *event, bool press)
{
    const Qt::KeyboardModifiers mods = event->modifiers() & ~Qt::KeypadModifier;
    if (press && event->key() == Qt::Key_Home && mods == Qt::ControlModifier) {
        if (m_available)
            emit homeRequested();
        return true;
    }
    if (mods & ~Qt::ShiftModifier)
        return false;
    if (press && event->key() == Qt::Key_I) {
        QComboBox *box = mods & Qt::ShiftModifier ? m_angular : m_linear;
        box->setCurrentIndex(std::max(1, (box->currentIndex() + 1) % box->count()));
        return true;
    }
    if (press && event->key() == Qt::Key_C && !mods) {
        if (!m_continuousAllowed)
            return true;
        m_linear->setCurrentIndex(0);
        m_angular->setCurrentIndex(0);
        return true;
    }
    int sign = 0;
    const int axis = axisForKey(event->key(), &sign);
    if (axis < 0)
        return false;
    // Auto-repeat: a held key is one continuous jog, or one step.
    if (event->isAutoRepeat())
        return true;
    if (press) {
        m_keyAxis = axis;
        if (m_available)
            emit jogPressed(axis, sign);
    } else if (m_keyAxis == axis) {
        m_keyAxis = -1;
        emit jogReleased(axis);
    }
    return true;
}

bool JogPanel::eventFilter(QObject *watched, QEvent *event)
{
    const QEvent::Type type = event->type();
    if ((type == QEvent::KeyPress || type == QEvent::KeyRelease) && keysActive()) {
        // Handled where the event is sent first (it then goes no further): the window (the
        // 3D view is a window of its own) or a widget of the main window.
        const bool ours
            = watched->isWindowType()
              || (watched->isWidgetType() && static_cast<QWidget *>(watched)->window() == m_window);
        if (ours)
            return handleKey(static_cast<QKeyEvent *>(event), type == QEvent::KeyPress);
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace hexamill::ui
