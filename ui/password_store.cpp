#include "ui/password_store.h"

#ifdef HEXAMILL_WITH_KEYCHAIN
#include <qt6keychain/keychain.h>
#endif

namespace hexamill::ui {

namespace {
const QString kKeychainService = QStringLiteral("HexaMill");
}

PasswordStore::PasswordStore(QObject *parent)
    : QObject(parent)
{}

bool PasswordStore::available()
{
#ifdef HEXAMILL_WITH_KEYCHAIN
    return true;
#else
    return false;
#endif
}

void PasswordStore::read(const QString &key,
                         std::function<void(bool ok, const QString &password)> done)
{
#ifdef HEXAMILL_WITH_KEYCHAIN
    auto *job = new QKeychain::ReadPasswordJob(kKeychainService, this);
    // Never the insecure fallback: it would write the password into a settings file.
    job->setInsecureFallback(false);
    job->setKey(key);
    connect(job, &QKeychain::Job::finished, this, [done = std::move(done)](QKeychain::Job *j) {
        const auto *r = static_cast<QKeychain::ReadPasswordJob *>(j);
        if (done)
            done(r->error() == QKeychain::NoError, r->textData());
    });
    job->start();
#else
    Q_UNUSED(key)
    if (done)
        done(false, {});
#endif
}

void PasswordStore::write(const QString &key, const QString &password,
                          std::function<void(const QString &error)> done)
{
#ifdef HEXAMILL_WITH_KEYCHAIN
    auto *job = new QKeychain::WritePasswordJob(kKeychainService, this);
    job->setInsecureFallback(false);
    job->setKey(key);
    job->setTextData(password);
    connect(job, &QKeychain::Job::finished, this, [done = std::move(done)](QKeychain::Job *j) {
        if (done)
            done(j->error() == QKeychain::NoError ? QString() : j->errorString());
    });
    job->start();
#else
    Q_UNUSED(key)
    Q_UNUSED(password)
    if (done)
        done(tr("HexaMill was built without a keyring (QtKeychain)"));
#endif
}

} // namespace hexamill::ui
