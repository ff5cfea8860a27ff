#pragma once

#include <signal.h>
#include <QObject>
#include <QString>
#include <array>

class QSocketNotifier;

namespace retrace::app {

/// The catchable signals that ask a process to end (SIGINT, SIGTERM, SIGHUP, SIGQUIT), delivered
/// as a Qt signal on the thread that made this object, so that a command that drives a robot
/// stops it before it exits instead of dying with the robot driving. The handler only writes the
/// signal's number to a socket pair (async-signal-safe); a QSocketNotifier reads it in the event
/// loop. While the object lives, further signals are absorbed too (the stop is not cut short);
/// its destruction brings the previous handlers back. One at a time in a process.
class TerminationSignals final : public QObject {
  Q_OBJECT

 public:
  /// The signals handled, in the order they are installed.
  static constexpr std::array<int, 4> kHandled = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

  explicit TerminationSignals(QObject* parent = nullptr);
  ~TerminationSignals() override;
  TerminationSignals(const TerminationSignals&) = delete;
  TerminationSignals& operator=(const TerminationSignals&) = delete;

  /// False when the handlers are not installed (another instance lives, or no socket pair could
  /// be made); the signals then keep their previous dispositions.
  bool isActive() const { return active_; }
  /// The first signal received so far (once the event loop has run), 0 when none.
  int received() const { return received_; }
  /// "SIGTERM", "SIGINT", ... for a handled signal; "signal N" otherwise.
  static QString name(int signalNumber);

 signals:
  /// A termination signal arrived: the first one and every later one.
  void requested(int signalNumber);

 private:
  void readPending();

  std::array<struct sigaction, kHandled.size()> previous_{};
  int readFd_ = -1;
  QSocketNotifier* notifier_ = nullptr;
  int received_ = 0;
  bool active_ = false;
};

}  // namespace retrace::app
