#include "app/TerminationSignals.h"

#include <sys/socket.h>
#include <unistd.h>
#include <QSocketNotifier>
#include <atomic>
#include <cerrno>

namespace retrace::app {

namespace {
/// The socket pair's write end, for the handler; -1 while no instance is active.
std::atomic<int> gWriteFd{-1};

extern "C" void onTerminationSignal(int number) {
  // Only async-signal-safe calls here: the event loop does the rest.
  const int savedErrno = errno;
  const int fd = gWriteFd.load(std::memory_order_relaxed);
  if (fd >= 0) {
    const auto byte = static_cast<unsigned char>(number);
    [[maybe_unused]] const ssize_t written = ::write(fd, &byte, 1);
  }
  errno = savedErrno;
}
}  // namespace

TerminationSignals::TerminationSignals(QObject* parent) : QObject(parent) {
  int fds[2] = {-1, -1};
  if (gWriteFd.load() >= 0) return;  // another instance is active
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, fds) != 0) return;
  readFd_ = fds[1];
  gWriteFd.store(fds[0]);
  notifier_ = new QSocketNotifier(readFd_, QSocketNotifier::Read, this);
  connect(notifier_, &QSocketNotifier::activated, this, [this] { readPending(); });
  struct sigaction action {};
  action.sa_handler = onTerminationSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (size_t i = 0; i < kHandled.size(); ++i) ::sigaction(kHandled[i], &action, &previous_[i]);
  active_ = true;
}

TerminationSignals::~TerminationSignals() {
  if (!active_) return;
  for (size_t i = 0; i < kHandled.size(); ++i) ::sigaction(kHandled[i], &previous_[i], nullptr);
  const int writeFd = gWriteFd.exchange(-1);
  delete notifier_;
  ::close(readFd_);
  ::close(writeFd);
}

QString TerminationSignals::name(int signalNumber) {
  switch (signalNumber) {
    case SIGINT:
      return QStringLiteral("SIGINT");
    case SIGTERM:
      return QStringLiteral("SIGTERM");
    case SIGHUP:
      return QStringLiteral("SIGHUP");
    case SIGQUIT:
      return QStringLiteral("SIGQUIT");
  }
  return QStringLiteral("signal %1").arg(signalNumber);
}

void TerminationSignals::readPending() {
  unsigned char bytes[16];
  ssize_t n = 0;
  while ((n = ::read(readFd_, bytes, sizeof bytes)) > 0) {
    for (ssize_t i = 0; i < n; ++i) {
      if (received_ == 0) received_ = bytes[i];
      emit requested(bytes[i]);
    }
  }
}

}  // namespace retrace::app
