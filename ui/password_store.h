#pragma once

#include <QObject>
#include <QString>

#include <functional>

namespace hexamill::ui {

/// Passwords in the system keyring (QtKeychain: the Secret Service, KWallet), never in
/// QSettings nor in a log: linuxcncrsh's connect and enable passwords. Asynchronous (a
/// keyring may ask the user to unlock it). Built without QtKeychain, nothing is stored and
/// available() is false: the operator types the passwords each time.
class PasswordStore : public QObject
{
    Q_OBJECT

public:
    explicit PasswordStore(QObject *parent = nullptr);

    static bool available();
    /// `done(ok, password)`; ok false when there is none or no keyring.
    void read(const QString &key, std::function<void(bool ok, const QString &password)> done);
    /// `done(error)`: empty on success.
    void write(const QString &key, const QString &password,
               std::function<void(const QString &error)> done = {});
};

} // namespace hexamill::ui
