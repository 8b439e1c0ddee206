#include "linuxcnc/rsh_client.h"

#include <QTcpSocket>

#include <algorithm>
#include <utility>

#ifdef __linux__
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#endif

namespace hexamill::linuxcnc {

namespace {

// A link that has not connected within this long counts as down (a remote host that drops
// the SYN would otherwise keep the caller waiting for the OS timeout, minutes).
constexpr int kMinConnectTimeoutMs = 3000;

/// Asks the kernel to acknowledge the next segments at once instead of delaying the ACK.
/// linuxcncrsh writes each reply on its own and leaves Nagle on, so with the poll's requests
/// sent together it would hold replies 2 to 11 until our delayed ACK of the first: measured
/// 44 ms per poll on localhost, against 0.2–0.3 ms with this (and 0.4 ms one at a time).
/// Linux only (TCP_QUICKACK); the flag lapses, so it is set again after every send and read.
void quickAck(QTcpSocket *socket)
{
#ifdef __linux__
    const qintptr fd = socket->socketDescriptor();
    if (fd < 0)
        return;
    int one = 1;
    ::setsockopt(int(fd), IPPROTO_TCP, TCP_QUICKACK, &one, sizeof one);
#else
    Q_UNUSED(socket);
#endif
}

bool isControlByte(char c)
{
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && c != '\t') || u == 0x7f;
}

QByteArray firstWord(const QByteArray &text)
{
    const qsizetype space = text.indexOf(' ');
    return space < 0 ? text : text.left(space);
}

} // namespace

QStringList RshReply::values() const
{
    QStringList words = reply.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (!words.isEmpty())
        words.removeFirst();
    return words;
}

RshClient::RshClient(QObject *parent)
    : QObject(parent)
    , m_socket(new QTcpSocket(this))
{
    m_replyTimer.setSingleShot(true);
    connect(&m_replyTimer, &QTimer::timeout, this, [this] {
        if (m_state == State::Connecting && !m_helloDone && m_queue.empty())
            fail(tr("could not connect to %1:%2 within %3 ms")
                     .arg(m_settings.host)
                     .arg(m_settings.port)
                     .arg(m_replyTimer.interval()));
        else if (!m_queue.empty())
            fail(tr("no reply to '%1' within %2 ms")
                     .arg(QString::fromUtf8(m_queue.front().secret ? m_queue.front().shown
                                                                   : m_queue.front().text))
                     .arg(m_replyTimer.interval()));
    });
    connect(m_socket, &QTcpSocket::connected, this, &RshClient::login);
    connect(m_socket, &QTcpSocket::readyRead, this, &RshClient::onReadyRead);
    connect(m_socket, &QTcpSocket::disconnected, this,
            [this] { fail(tr("LinuxCNC closed the connection")); });
    connect(m_socket, &QTcpSocket::errorOccurred, this, &RshClient::onSocketError);
}

RshClient::~RshClient()
{
    // No callbacks into a half-destroyed owner.
    m_queue.clear();
    m_state = State::Disconnected;
    m_socket->abort();
}

void RshClient::connectToServer(const RshSettings &settings)
{
    disconnectFromServer();
    m_settings = settings;
    m_settings.maxLineBytes = std::max(64, m_settings.maxLineBytes);
    m_settings.replyTimeoutMs = std::max(1, m_settings.replyTimeoutMs);
    m_settings.loginTimeoutMs = std::max(m_settings.replyTimeoutMs, m_settings.loginTimeoutMs);
#ifndef __linux__
    // Without TCP_QUICKACK (quickAck) a batch waits ~40 ms for the delayed ACK: one at a time
    // is faster there.
    m_settings.pipelineDepth = 1;
#endif
    m_partial.clear();
    m_sentEchoes.clear();
    m_secretLines.clear();
    m_helloDone = false;
    // Qt's own buffer is bounded too: a peer that floods without line ends cannot fill memory
    // between two readyRead()s.
    m_socket->setReadBufferSize(qint64(m_settings.maxLineBytes) * 4);
    setState(State::Connecting);
    m_replyTimer.start(std::max(kMinConnectTimeoutMs, m_settings.replyTimeoutMs));
    m_socket->connectToHost(m_settings.host, m_settings.port);
}

void RshClient::disconnectFromServer()
{
    if (m_state == State::Disconnected)
        return;
    setState(State::Disconnected);
    m_replyTimer.stop();
    m_socket->abort();
    finishQueue();
}

void RshClient::login()
{
    m_replyTimer.stop();
    // Our requests go out at once (a batch is one write anyway; a `set` behind it is not held
    // for the ACK of the batch).
    m_socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    Request hello;
    hello.text = "hello " + m_settings.connectPassword.toUtf8() + ' '
                 + m_settings.clientName.toUtf8() + " 1.0";
    hello.login = true;
    hello.keyword = "HELLO";
    hello.secret = true;
    hello.shown = "hello ***** " + m_settings.clientName.toUtf8() + " 1.0";
    hello.skipEcho = true;
    hello.done = [this](const RshReply &r) {
        if (!r.ok || !r.reply.startsWith(QLatin1String("HELLO ACK"))) {
            fail(tr("linuxcncrsh refused the connect password (hello: %1)").arg(r.reply));
            return;
        }
        m_helloDone = true;
    };
    enqueue(std::move(hello));
    // Echo is on and verbose off on a new connection: `set echo off` is echoed and has no
    // reply; from `set verbose on` on, every set has its ACK or NAK and nothing is echoed.
    Request echoOff;
    echoOff.text = "set echo off";
    echoOff.expectsReply = false;
    echoOff.login = true;
    enqueue(std::move(echoOff));
    Request verbose;
    verbose.text = "set verbose on";
    verbose.login = true;
    verbose.keyword = "SET VERBOSE";
    verbose.isSet = true;
    verbose.skipEcho = true;
    enqueue(std::move(verbose));
    Request enable;
    enable.text = "set enable " + m_settings.enablePassword.toUtf8();
    enable.login = true;
    enable.keyword = "SET ENABLE";
    enable.isSet = true;
    enable.secret = true;
    enable.shown = "set enable *****";
    enable.done = [this](const RshReply &r) {
        if (!r.ok) {
            fail(tr("linuxcncrsh refused the enable password"));
            return;
        }
        setState(State::Ready);
        emit ready(m_settings.host);
    };
    enqueue(std::move(enable));
}

void RshClient::get(const QString &what, Callback done)
{
    Request r;
    r.text = "get " + what.toUtf8();
    r.keyword = firstWord(what.toUtf8()).toUpper();
    r.done = std::move(done);
    enqueue(std::move(r));
}

void RshClient::set(const QString &what, Callback done)
{
    Request r;
    r.text = "set " + what.toUtf8();
    r.keyword = "SET " + firstWord(what.toUtf8()).toUpper();
    r.isSet = true;
    r.done = std::move(done);
    enqueue(std::move(r));
}

void RshClient::enqueue(Request request)
{
    if (m_state == State::Disconnected) {
        // Answered later, not from inside the caller (which may be a callback of ours).
        if (request.done)
            QTimer::singleShot(0, this, [done = std::move(request.done)] { done(RshReply{}); });
        return;
    }
    m_queue.push_back(std::move(request));
    sendNext();
}

void RshClient::sendNext()
{
    while (m_sent < m_queue.size() && m_socket->state() == QAbstractSocket::ConnectedState) {
        // During the login one at a time (its echoes and the reply-less `set echo off` are
        // told apart by order); then up to pipelineDepth ahead.
        if (m_sent > 0
            && (m_state != State::Ready
                || m_sent >= std::size_t(std::max(1, m_settings.pipelineDepth))))
            return;
        Request &r = m_queue[m_sent];
        m_socket->write(r.text + "\r\n");
        emit traffic(true, QString::fromUtf8(r.secret ? r.shown : r.text));
        m_sentEchoes.append(r.text.toUpper());
        if (m_sentEchoes.size() > 8)
            m_sentEchoes.removeFirst();
        if (r.secret)
            m_secretLines.append(r.text.toUpper());
        if (r.expectsReply) {
            if (++m_sent == 1)
                timeFront();
            quickAck(m_socket);
            continue;
        }
        // (Only in the login, at the front: nothing is out before it.)
        Request done = std::move(r);
        m_queue.pop_front();
        if (done.done)
            done.done(RshReply{true, {}});
    }
}

void RshClient::timeFront()
{
    if (m_sent == 0) {
        m_replyTimer.stop();
        return;
    }
    const Request &r = m_queue.front();
    m_replyTimer.start(r.login ? m_settings.loginTimeoutMs : m_settings.replyTimeoutMs);
}

void RshClient::onReadyRead()
{
    char chunk[1024];
    while (m_state != State::Disconnected && m_socket->bytesAvailable() > 0) {
        const qint64 n = m_socket->read(chunk, sizeof chunk);
        if (n <= 0)
            return;
        if (m_sent > 1)
            quickAck(m_socket); // more replies to come (see quickAck)
        for (qint64 i = 0; i < n && m_state != State::Disconnected; ++i) {
            const char c = chunk[i];
            if (c == '\r' || c == '\n') {
                if (!m_partial.isEmpty()) {
                    const QByteArray line = std::exchange(m_partial, {});
                    onLine(line);
                }
            } else if (isControlByte(c)) {
                fail(tr("garbage from linuxcncrsh (control byte 0x%1)")
                         .arg(int(static_cast<unsigned char>(c)), 2, 16, QLatin1Char('0')));
            } else if (m_partial.size() >= m_settings.maxLineBytes) {
                fail(tr("a reply line from linuxcncrsh is longer than %1 bytes")
                         .arg(m_settings.maxLineBytes));
            } else {
                m_partial.append(c);
            }
        }
    }
}

bool RshClient::matches(const Request &r, const QByteArray &upper, bool &ok) const
{
    if (r.isSet) {
        ok = upper == r.keyword + " ACK";
        return ok || upper == r.keyword + " NAK";
    }
    if (upper == "GET " + r.keyword + " NAK" || upper == r.keyword + " NAK") {
        ok = false;
        return true;
    }
    ok = true;
    return upper == r.keyword || upper.startsWith(r.keyword + ' ');
}

void RshClient::onLine(const QByteArray &raw)
{
    const QByteArray line = raw.trimmed();
    if (line.isEmpty())
        return;
    const QByteArray upper = line.toUpper();
    const bool isEcho = m_sentEchoes.contains(upper);
    if (!isEcho || m_queue.empty() || !m_queue.front().skipEcho)
        emit traffic(false, shown(line));
    if (m_sent == 0) {
        fail(tr("unexpected line from linuxcncrsh: '%1'").arg(shown(line)));
        return;
    }
    Request &r = m_queue.front();
    if (r.skipEcho && isEcho)
        return; // before matching: the echo of "hello ..." would pass for its reply
    bool ok = false;
    if (!matches(r, upper, ok)) {
        fail(tr("reply '%1' does not answer '%2'")
                 .arg(shown(line), QString::fromUtf8(r.secret ? r.shown : r.text)));
        return;
    }
    Request done = std::move(r);
    m_queue.pop_front();
    --m_sent;
    timeFront(); // the next one sent ahead: from this reply on
    if (done.done)
        done.done(RshReply{ok, QString::fromUtf8(line)});
    if (m_state != State::Disconnected)
        sendNext();
}

QString RshClient::shown(const QByteArray &line) const
{
    // An echo of a login line holds a password: never into a log or a message.
    if (m_secretLines.contains(line.toUpper()))
        return tr("(echo of a line with a password)");
    return QString::fromUtf8(line.left(120));
}

void RshClient::onSocketError(QAbstractSocket::SocketError error)
{
    if (error == QAbstractSocket::RemoteHostClosedError)
        fail(tr("LinuxCNC closed the connection"));
    else
        fail(tr("connection to %1:%2 failed: %3")
                 .arg(m_settings.host)
                 .arg(m_settings.port)
                 .arg(m_socket->errorString()));
}

void RshClient::fail(const QString &reason)
{
    if (m_state == State::Disconnected)
        return;
    setState(State::Disconnected);
    m_replyTimer.stop();
    m_socket->abort();
    m_partial.clear();
    emit linkDown(reason);
    finishQueue();
}

void RshClient::finishQueue()
{
    std::deque<Request> dropped;
    dropped.swap(m_queue);
    m_sent = 0;
    for (Request &r : dropped)
        if (r.done)
            r.done(RshReply{});
}

void RshClient::setState(State state)
{
    if (m_state == state)
        return;
    m_state = state;
    emit stateChanged(state);
}

} // namespace hexamill::linuxcnc
