#include "ui/help/welcome_page.h"

#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace hexamill::ui {

namespace {

QLabel *welcomeHeading(QWidget *parent, int pointDelta)
{
    auto *label = new QLabel(parent);
    QFont f = label->font();
    f.setBold(true);
    f.setPointSize(f.pointSize() + pointDelta);
    label->setFont(f);
    label->setWordWrap(true);
    return label;
}

void clearLayout(QVBoxLayout *layout)
{
    while (QLayoutItem *item = layout->takeAt(0)) {
        delete item->widget();
        delete item;
    }
}

} // namespace

WelcomePage::WelcomePage(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("WelcomePage"));
    auto *content = new QWidget;
    auto *layout = new QVBoxLayout(content);
    m_title = welcomeHeading(content, 3);
    m_new = new QPushButton(content);
    m_open = new QPushButton(content);
    m_new->setObjectName(QStringLiteral("WelcomeNew"));
    m_open->setObjectName(QStringLiteral("WelcomeOpen"));
    m_examplesTitle = welcomeHeading(content, 1);
    m_recentTitle = welcomeHeading(content, 1);
    m_noRecent = new QLabel(content);
    m_examples = new QVBoxLayout;
    m_recent = new QVBoxLayout;
    m_examples->setSpacing(0);
    m_recent->setSpacing(0);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_new);
    buttons->addWidget(m_open);
    buttons->addStretch(1);
    layout->addWidget(m_title);
    layout->addLayout(buttons);
    layout->addSpacing(6);
    layout->addWidget(m_examplesTitle);
    layout->addLayout(m_examples);
    layout->addSpacing(6);
    layout->addWidget(m_recentTitle);
    layout->addWidget(m_noRecent);
    layout->addLayout(m_recent);
    layout->addStretch(1);
    // A small screen: the lists scroll instead of growing the dock.
    auto *scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // names elide, not scroll
    scroll->setWidget(content);
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);
    setFocusProxy(m_new);
    connect(m_new, &QPushButton::clicked, this, &WelcomePage::newRequested);
    connect(m_open, &QPushButton::clicked, this, &WelcomePage::openDialogRequested);
    retranslate();
    refresh();
}

QString WelcomePage::examplesDirectory()
{
    // Installed (DEB: /usr/share/hexamill, AppImage: usr/share beside usr/bin), then the
    // source tree of a development build.
    QStringList candidates{QCoreApplication::applicationDirPath()
                           + QStringLiteral("/../share/hexamill/examples")};
    candidates += QStandardPaths::locateAll(QStandardPaths::GenericDataLocation,
                                            QStringLiteral("hexamill/examples"),
                                            QStandardPaths::LocateDirectory);
#ifdef HEXAMILL_SOURCE_EXAMPLES_DIR
    candidates << QStringLiteral(HEXAMILL_SOURCE_EXAMPLES_DIR);
#endif
    for (const QString &dir : candidates)
        if (QFileInfo(dir).isDir() && !QDir(dir).entryList({QStringLiteral("*.nc")}).isEmpty())
            return QDir(dir).canonicalPath();
    return {};
}

QStringList WelcomePage::examples()
{
    const QString dir = examplesDirectory();
    if (dir.isEmpty())
        return {};
    QStringList out;
    for (const QString &name : QDir(dir).entryList({QStringLiteral("*.nc")}, QDir::Files))
        out << QDir(dir).filePath(name);
    return out;
}

void WelcomePage::refresh()
{
    fillList(m_examples, examples(), QStringLiteral("example"));
    QStringList recent;
    for (const QString &f : QSettings().value(QStringLiteral("files/recent")).toStringList())
        if (QFileInfo::exists(f))
            recent << f;
    fillList(m_recent, recent, QStringLiteral("recent"));
    m_noRecent->setVisible(recent.isEmpty());
}

void WelcomePage::fillList(QVBoxLayout *layout, const QStringList &paths, const QString &kind)
{
    clearLayout(layout);
    for (const QString &path : paths) {
        auto *b = new QPushButton(QFileInfo(path).fileName(), this);
        b->setFlat(true);
        b->setStyleSheet(QStringLiteral("text-align: left; padding: 1px 8px;"));
        b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        b->setCursor(Qt::PointingHandCursor);
        b->setToolTip(QDir::toNativeSeparators(path));
        b->setProperty("path", path);
        b->setProperty("kind", kind);
        connect(b, &QPushButton::clicked, this, [this, path] { emit openRequested(path); });
        layout->addWidget(b);
    }
}

void WelcomePage::retranslate()
{
    m_title->setText(tr("Welcome to HexaMill"));
    m_new->setText(tr("New Program"));
    m_open->setText(tr("Open a Program…"));
    m_examplesTitle->setText(tr("Examples", "example programs shipped with HexaMill"));
    m_recentTitle->setText(tr("Recent Files"));
    m_noRecent->setText(tr("None yet: the programs you open are listed here."));
}

void WelcomePage::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void WelcomePage::showEvent(QShowEvent *event)
{
    refresh();
    QWidget::showEvent(event);
}

} // namespace hexamill::ui
