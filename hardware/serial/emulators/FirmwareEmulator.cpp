#include "hardware/serial/emulators/FirmwareEmulator.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSocketNotifier>
#include <QTimer>
#include <cerrno>
#include <cmath>
#include <numbers>

#include "core/Clock.h"
#include "hardware/Logging.h"
#include "hardware/sim/Kinematics.h"

namespace retrace::hw::serial {

FirmwareEmulator::FirmwareEmulator(EmulatorSettings settings, QObject* parent)
    : QObject(parent), settings_(settings), truth_(settings.start), random_(settings.seed) {
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, [this] { tick(); });
}

FirmwareEmulator::~FirmwareEmulator() { unplug(); }

bool FirmwareEmulator::start(QString* error) {
  clock_.start();
  t_s_ = externalClock_ ? externalClock_->now_s() : 0.0;
  if (!plugIn(error)) return false;
  if (!externalClock_) timer_->start(settings_.tick_period_ms);
  return true;
}

bool FirmwareEmulator::plugIn(QString* error) {
  if (master_ >= 0) return true;
  char name[256] = {};
  if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) {
    if (error)
      *error = QCoreApplication::translate("FirmwareEmulator", "openpty failed: %1")
                   .arg(QString::fromLocal8Bit(strerror(errno)));
    master_ = slave_ = -1;
    return false;
  }
  termios raw{};
  if (::tcgetattr(slave_, &raw) == 0) {
    ::cfmakeraw(&raw);
    ::tcsetattr(slave_, TCSANOW, &raw);
  }
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  slavePath_ = QString::fromLocal8Bit(name);
  if (!linkPath_.isEmpty()) {
    // Only a symlink (one a previous run left) is replaced: never a file or folder of the user's.
    const QFileInfo existing(linkPath_);
    if (existing.isSymLink()) {
      QFile::remove(linkPath_);
    } else if (existing.exists()) {
      if (error)
        *error = QCoreApplication::translate("FirmwareEmulator",
                                             "cannot make the link %1: something that is not a "
                                             "symlink is in the way")
                     .arg(linkPath_);
      unplug();
      return false;
    }
    if (!QFile::link(slavePath_, linkPath_)) {
      if (error)
        *error = QCoreApplication::translate("FirmwareEmulator", "cannot make the link %1 to %2")
                     .arg(linkPath_, slavePath_);
      unplug();
      return false;
    }
  }
  notifier_ = new QSocketNotifier(master_, QSocketNotifier::Read, this);
  connect(notifier_, &QSocketNotifier::activated, this, [this] { readMaster(); });
  setWheelSpeeds(0.0, 0.0);
  onPlugIn();
  qCInfo(lcSerial) << "emulator plugged in at" << slavePath_;
  return true;
}

void FirmwareEmulator::unplug() {
  if (master_ < 0) return;
  advance();
  delete notifier_;
  notifier_ = nullptr;
  ::close(master_);
  ::close(slave_);
  master_ = slave_ = -1;
  if (!linkPath_.isEmpty() && QFileInfo(linkPath_).isSymLink()) QFile::remove(linkPath_);
  qCInfo(lcSerial) << "emulator unplugged from" << slavePath_;
  slavePath_.clear();
  // The cable is out: the firmware loses power to the motors in this emulation.
  setWheelSpeeds(0.0, 0.0);
}

void FirmwareEmulator::setFault(EmulatorFault fault, bool on) {
  const unsigned bit = 1u << unsigned(fault);
  faults_ = on ? (faults_ | bit) : (faults_ & ~bit);
}

bool FirmwareEmulator::encoderJumpDue() {
  if (!fault(EmulatorFault::EncoderJump)) return false;
  return ++encoderReadings_ % 10 == 0;
}

void FirmwareEmulator::send(const QByteArray& original) {
  if (master_ < 0 || fault(EmulatorFault::Silence)) return;
  std::uniform_int_distribution<int> randomByte(0, 255);
  QByteArray bytes = original;
  if (fault(EmulatorFault::Noise)) {
    for (char& c : bytes) c = char(randomByte(random_));
  } else if (fault(EmulatorFault::Truncated)) {
    bytes.truncate(bytes.size() / 2);
  } else if (fault(EmulatorFault::HeaderOnly)) {
    bytes = headerBytes();
  } else if (fault(EmulatorFault::OversizedLength)) {
    bytes = oversized(bytes);
  } else if (fault(EmulatorFault::Flood)) {
    bytes.resize(40 * 1024);
    for (char& c : bytes) c = char(randomByte(random_));
  }
  QByteArray out;
  // A noisy line: a burst of random bytes before one write in three.
  if (fault(EmulatorFault::Garbage) && std::uniform_int_distribution<int>(0, 2)(random_) == 0) {
    std::uniform_int_distribution<int> byte(0, 255);
    const int n = std::uniform_int_distribution<int>(1, 12)(random_);
    for (int i = 0; i < n; ++i) out.append(char(byte(random_)));
  }
  out.append(bytes);
  // A full pty buffer (nobody reading) drops bytes, as a UART without flow control does.
  const ssize_t written = ::write(master_, out.constData(), size_t(out.size()));
  if (written > 0) sent_ += written;
}

void FirmwareEmulator::setWheelSpeeds(double left_mps, double right_mps) {
  advance();
  if (left_mps == left_mps_ && right_mps == right_mps_) return;
  left_mps_ = left_mps;
  right_mps_ = right_mps;
  emit wheelSpeedsChanged(left_mps, right_mps);
}

void FirmwareEmulator::advance() {
  if (!clock_.isValid()) return;
  const double now = externalClock_ ? externalClock_->now_s() : clock_.nsecsElapsed() * 1e-9;
  const double dt = now - t_s_;
  if (dt <= 0) return;
  t_s_ = now;
  const double dl = left_mps_ * dt;
  const double dr = right_mps_ * dt;
  leftTravel_m_ += dl;
  rightTravel_m_ += dr;
  const double dh_deg = (dl - dr) / settings_.wheel_base_m * 180.0 / std::numbers::pi;
  truth_ = sim::integrateArc(truth_, (dl + dr) / 2.0, dh_deg);
}

void FirmwareEmulator::readMaster() {
  char buffer[512];
  while (master_ >= 0) {
    const ssize_t n = ::read(master_, buffer, sizeof buffer);
    if (n > 0) {
      received_ += n;
      const QByteArray bytes(buffer, int(n));
      receivedTail_.append(bytes);
      if (receivedTail_.size() > kReceivedTailBytes)
        receivedTail_.remove(0, receivedTail_.size() - kReceivedTailBytes);
      onReceived(bytes);
      continue;
    }
    if (n < 0 && errno == EIO) {
      // No process has the slave open: nothing to read until one does.
      notifier_->setEnabled(false);
      QTimer::singleShot(20, this, [this] {
        if (notifier_) notifier_->setEnabled(true);
      });
    }
    break;
  }
}

void FirmwareEmulator::tick() {
  advance();
  if (master_ >= 0) onTick();
}

}  // namespace retrace::hw::serial
