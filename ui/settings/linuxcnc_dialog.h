#pragma once

#include "ui/linuxcnc_backend.h"

#include <QDialog>

class QCheckBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace hexamill::ui {

class PasswordStore;

/// Machine ▸ Connect to LinuxCNC…: where linuxcncrsh listens (host, port), its connect and
/// enable passwords, and the path mapping (a local folder → the folder LinuxCNC sees it as).
/// Host, port and folders are kept in QSettings; the passwords only in the system keyring
/// (PasswordStore), never in QSettings. A host that is not this computer gets a warning:
/// linuxcncrsh sends the passwords in clear text.
class LinuxcncDialog : public QDialog
{
    Q_OBJECT

public:
    explicit LinuxcncDialog(PasswordStore *passwords, QWidget *parent = nullptr);

    LinuxcncConnection connection() const;
    /// Fills the fields (the passwords too).
    void setConnection(const LinuxcncConnection &connection);
    /// Stores the connection: host, port and folders in QSettings, the passwords (if
    /// "Remember" is checked) in the keyring. `done(error)` when the keyring answered.
    void store(std::function<void(const QString &error)> done = {});

    /// The last connection's host, port and folders from QSettings (default passwords).
    static LinuxcncConnection loadSettings();
    /// The keyring's key for a password of `connection` ("connect" or "enable").
    static QString passwordKey(const LinuxcncConnection &connection, const QString &which);

    QLineEdit *hostEdit() const { return m_host; }
    QLabel *warningLabel() const { return m_warning; }

private:
    void updateWarning();
    void readPasswords();

    PasswordStore *m_passwords;
    QLineEdit *m_host, *m_connectPw, *m_enablePw, *m_local, *m_remote;
    QSpinBox *m_port;
    QCheckBox *m_remember;
    QLabel *m_warning, *m_keyring;
};

} // namespace hexamill::ui
