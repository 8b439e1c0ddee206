#include "ui/settings/linuxcnc_dialog.h"

#include "linuxcnc/run_command.h"
#include "ui/password_store.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace hexamill::ui {

namespace {

QLineEdit *passwordEdit(QWidget *parent)
{
    auto *e = new QLineEdit(parent);
    e->setEchoMode(QLineEdit::Password);
    return e;
}

} // namespace

LinuxcncDialog::LinuxcncDialog(PasswordStore *passwords, QWidget *parent)
    : QDialog(parent)
    , m_passwords(passwords)
    , m_host(new QLineEdit(this))
    , m_connectPw(passwordEdit(this))
    , m_enablePw(passwordEdit(this))
    , m_local(new QLineEdit(this))
    , m_remote(new QLineEdit(this))
    , m_port(new QSpinBox(this))
    , m_remember(new QCheckBox(tr("Remember the passwords in the system keyring"), this))
    , m_warning(new QLabel(this))
    , m_keyring(new QLabel(this))
{
    setObjectName(QStringLiteral("LinuxcncDialog"));
    setWindowTitle(tr("Connect to LinuxCNC"));
    m_port->setRange(1, 65535);
    m_local->setPlaceholderText(tr("(LinuxCNC sees the same paths)"));
    m_remote->setPlaceholderText(tr("the same folder as LinuxCNC sees it"));
    auto *browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir
            = QFileDialog::getExistingDirectory(this, tr("Local folder"), m_local->text());
        if (!dir.isEmpty())
            m_local->setText(dir);
    });
    auto *localRow = new QHBoxLayout;
    localRow->addWidget(m_local, 1);
    localRow->addWidget(browse);

    auto *form = new QFormLayout;
    form->addRow(tr("&Host:"), m_host);
    form->addRow(tr("&Port:"), m_port);
    form->addRow(tr("&Connect password:"), m_connectPw);
    form->addRow(tr("&Enable password:"), m_enablePw);
    form->addRow(QString(), m_remember);
    // (A row of a layout has no buddy of its own: the label gets the line edit.)
    auto *localLabel = new QLabel(tr("&Local folder:"), this);
    localLabel->setBuddy(m_local);
    form->addRow(localLabel, localRow);
    form->addRow(tr("LinuxCNC &sees it as:"), m_remote);

    m_warning->setWordWrap(true);
    m_warning->setStyleSheet(QStringLiteral("color:#b06000"));
    m_keyring->setWordWrap(true);
    m_remember->setChecked(PasswordStore::available());
    m_remember->setEnabled(PasswordStore::available());
    if (!PasswordStore::available())
        m_keyring->setText(tr("This HexaMill was built without a keyring: the passwords are "
                              "not stored; type them each time."));

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    buttons->addButton(tr("C&onnect"), QDialogButtonBox::AcceptRole);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("linuxcncrsh, LinuxCNC's text protocol on TCP (DISPLAY = "
                                    "linuxcncrsh in its INI, or linuxcncrsh started beside "
                                    "it)."),
                                 this));
    layout->addLayout(form);
    layout->addWidget(m_warning);
    layout->addWidget(m_keyring);
    layout->addWidget(buttons);
    connect(m_host, &QLineEdit::textChanged, this, &LinuxcncDialog::updateWarning);
    connect(m_host, &QLineEdit::editingFinished, this, &LinuxcncDialog::readPasswords);
    connect(m_port, &QSpinBox::editingFinished, this, &LinuxcncDialog::readPasswords);
    setConnection(loadSettings());
    readPasswords();
}

LinuxcncConnection LinuxcncDialog::connection() const
{
    LinuxcncConnection c;
    c.rsh.host = m_host->text().trimmed().isEmpty() ? QStringLiteral("localhost")
                                                    : m_host->text().trimmed();
    c.rsh.port = quint16(m_port->value());
    c.rsh.connectPassword = m_connectPw->text();
    c.rsh.enablePassword = m_enablePw->text();
    c.localFolder = m_local->text().trimmed();
    c.remoteFolder = m_remote->text().trimmed();
    return c;
}

void LinuxcncDialog::setConnection(const LinuxcncConnection &c)
{
    m_host->setText(c.rsh.host);
    m_port->setValue(c.rsh.port);
    m_connectPw->setText(c.rsh.connectPassword);
    m_enablePw->setText(c.rsh.enablePassword);
    m_local->setText(c.localFolder);
    m_remote->setText(c.remoteFolder);
    updateWarning();
}

void LinuxcncDialog::updateWarning()
{
    const QString host = m_host->text().trimmed();
    m_warning->setText(host.isEmpty() || linuxcnc::isLocalHost(host.toStdString())
                           ? QString()
                           : tr("%1 is not this computer: linuxcncrsh sends its passwords in "
                                "clear text, so anyone on the network between can read them.")
                                 .arg(host));
    m_warning->setVisible(!m_warning->text().isEmpty());
}

void LinuxcncDialog::readPasswords()
{
    const LinuxcncConnection c = connection();
    for (const char *which : {"connect", "enable"}) {
        QLineEdit *edit = qstrcmp(which, "connect") == 0 ? m_connectPw : m_enablePw;
        QPointer<QLineEdit> guard(edit);
        m_passwords->read(passwordKey(c, QString::fromLatin1(which)),
                          [guard](bool ok, const QString &password) {
                              if (ok && guard)
                                  guard->setText(password);
                          });
    }
}

QString LinuxcncDialog::passwordKey(const LinuxcncConnection &c, const QString &which)
{
    return QStringLiteral("linuxcncrsh/%1:%2/%3").arg(c.rsh.host).arg(c.rsh.port).arg(which);
}

LinuxcncConnection LinuxcncDialog::loadSettings()
{
    QSettings s;
    LinuxcncConnection c;
    c.rsh.host = s.value(QStringLiteral("linuxcnc/host"), c.rsh.host).toString();
    c.rsh.port = quint16(s.value(QStringLiteral("linuxcnc/port"), c.rsh.port).toUInt());
    c.localFolder = s.value(QStringLiteral("linuxcnc/localFolder")).toString();
    c.remoteFolder = s.value(QStringLiteral("linuxcnc/remoteFolder")).toString();
    return c;
}

void LinuxcncDialog::store(std::function<void(const QString &error)> done)
{
    const LinuxcncConnection c = connection();
    QSettings s;
    s.setValue(QStringLiteral("linuxcnc/host"), c.rsh.host);
    s.setValue(QStringLiteral("linuxcnc/port"), c.rsh.port);
    s.setValue(QStringLiteral("linuxcnc/localFolder"), c.localFolder);
    s.setValue(QStringLiteral("linuxcnc/remoteFolder"), c.remoteFolder);
    if (!m_remember->isChecked()) {
        if (done)
            done({});
        return;
    }
    m_passwords->write(passwordKey(c, QStringLiteral("connect")), c.rsh.connectPassword,
                       [this, c, done](const QString &error) {
                           if (!error.isEmpty()) {
                               if (done)
                                   done(error);
                               return;
                           }
                           m_passwords->write(passwordKey(c, QStringLiteral("enable")),
                                              c.rsh.enablePassword, done);
                       });
}

} // namespace hexamill::ui
