#pragma once

#include <QAbstractSocket>
#include <QByteArray>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <deque>
#include <functional>

class QTcpSocket;

namespace hexamill::linuxcnc {

/// Where linuxcncrsh listens and how to log in (man linuxcncrsh: `hello`, `set enable`).
struct RshSettings
{
    QString host = QStringLiteral("localhost");
    quint16 port = 5007;
    QString connectPassword = QStringLiteral("EMC");   ///< never logged
    QString enablePassword = QStringLiteral("EMCTOO"); ///< never logged
    QString clientName = QStringLiteral("hexamill");
    int replyTimeoutMs = 900; ///< one reply; over it the link counts as hung
    /// One reply during the login: a LinuxCNC that has just started answers its first
    /// requests only once its task is up (seen: over 1 s for `set enable`).
    int loginTimeoutMs = 10000;
    int maxLineBytes = 4096; ///< a longer reply line is a protocol error
    /// Requests sent before the replies to the earlier ones came (once logged in; the login
    /// goes one at a time, its echoes are told apart by order). linuxcncrsh reads its socket
    /// line by line and answers in order, so a poll's requests go out together and cost one
    /// round trip instead of one each. 1: one at a time.
    int pipelineDepth = 16;
};

/// The outcome of one request: `ok` false for a NAK (`reply` holds it) or when the link went
/// down before the reply (`reply` empty).
struct RshReply
{
    bool ok = false;
    QString reply; ///< the whole reply line, e.g. "JOINT_POS 1.0 2.0 ..."
    /// The reply's words after the keyword ("JOINT_POS 1 2" -> {"1", "2"}).
    QStringList values() const;
};

/// A linuxcncrsh client, fully asynchronous on the thread it lives on (no blocking waits):
/// connects, logs in (hello, echo off, verbose on, enable) one request at a time, then sends
/// up to pipelineDepth requests ahead of their replies, matching each reply line in order to
/// the oldest request not answered yet. Lines may end in any mix of CR and LF (linuxcncrsh ends
/// `set` replies in "\n\r"); empty lines are skipped.
///
/// Faults end the link, never retry: a reply slower than replyTimeoutMs (counted from the
/// request, or from the reply before it when it was sent ahead), a line over
/// maxLineBytes (memory stays bounded by it), a line that answers no request or has control
/// bytes, or the socket closing. Then every queued request is answered with ok = false and
/// dropped, and linkDown() is emitted once. Nothing is ever sent again until the caller calls
/// connectToServer() and sends anew; a program open or run is never repeated on its own.
/// A hang shows only while a request is out: keep polling (LinuxcncMachine does) to have a
/// silent LinuxCNC reported within replyTimeoutMs plus the poll interval.
class RshClient : public QObject
{
    Q_OBJECT

public:
    enum class State {
        Disconnected, ///< no link (at the start, after disconnectFromServer() or a fault)
        Connecting,   ///< TCP connect and the login
        Ready,        ///< logged in and enabled: requests are sent
    };
    Q_ENUM(State)

    using Callback = std::function<void(const RshReply &)>;

    explicit RshClient(QObject *parent = nullptr);
    ~RshClient() override;

    State state() const { return m_state; }
    const RshSettings &settings() const { return m_settings; }

    /// Opens the link and logs in; ready() or linkDown() follows.
    void connectToServer(const RshSettings &settings);
    /// Closes the link (queued requests are answered with ok = false); no linkDown().
    void disconnectFromServer();

    /// `get WHAT`: the callback receives the reply (ok false on "GET WHAT NAK").
    void get(const QString &what, Callback done = {});
    /// `set WHAT`: ok for "SET KEYWORD ACK", false for NAK.
    void set(const QString &what, Callback done = {});

    /// Ends the link as a fault (e.g. a reply the caller cannot parse): linkDown(reason).
    void dropLink(const QString &reason) { fail(reason); }

    /// Requests sent or queued but not answered yet.
    int pendingRequests() const { return int(m_queue.size()); }

signals:
    void stateChanged(hexamill::linuxcnc::RshClient::State state);
    void ready(const QString &serverName);
    /// The link ended by a fault: `reason` says which (never a password).
    void linkDown(const QString &reason);
    /// Every line sent (passwords masked) and received, for a diagnostics log.
    void traffic(bool sent, const QString &line);

private:
    struct Request
    {
        QByteArray text;    ///< what is sent, without the line end
        QByteArray keyword; ///< the reply's first words, upper case ("SET MODE", "JOINT_POS")
        bool isSet = false;
        bool expectsReply = true; ///< `set echo off` before verbose: no reply
        bool skipEcho = false;    ///< during the login: drop the echo of earlier lines
        bool secret = false;      ///< holds a password: logged as `shown`
        QByteArray shown;         ///< the text with the password as "*****"
        bool login = false;       ///< times out after loginTimeoutMs
        Callback done;
    };

    void enqueue(Request request);
    void sendNext();
    /// The reply timer for the oldest request not answered (stopped when none is out).
    void timeFront();
    void onReadyRead();
    void onLine(const QByteArray &line);
    bool matches(const Request &request, const QByteArray &upper, bool &ok) const;
    void fail(const QString &reason);
    void finishQueue();
    void setState(State state);
    void login();
    void onSocketError(QAbstractSocket::SocketError error);
    QString shown(const QByteArray &line) const;

    QTcpSocket *m_socket = nullptr;
    RshSettings m_settings;
    State m_state = State::Disconnected;
    std::deque<Request> m_queue; ///< the first m_sent were sent (in order), the rest wait
    std::size_t m_sent = 0;
    QByteArray m_partial;         ///< the line being received (≤ maxLineBytes)
    QByteArrayList m_sentEchoes;  ///< the last lines sent (upper case): their echoes
    QByteArrayList m_secretLines; ///< lines sent with a password (upper case)
    QTimer m_replyTimer;
    bool m_helloDone = false;
};

} // namespace hexamill::linuxcnc
