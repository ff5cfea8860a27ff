#include "hardware/serial/ArduinoProtocol.h"

#include <QList>
#include <cmath>

namespace retrace::hw::serial::arduino {

namespace {
constexpr int kMaxLine = 64;
}

int ticksPerFrame(double wheel_mps, double ticksPerMetre, double pidRate_hz) {
  return int(std::lround(wheel_mps * ticksPerMetre / pidRate_hz));
}

double wheelSpeed_mps(int ticks, double ticksPerMetre, double pidRate_hz) {
  return double(ticks) * pidRate_hz / ticksPerMetre;
}

QByteArray encodeMotorTargets(int left, int right) {
  return QByteArrayLiteral("m ") + QByteArray::number(left) + ' ' + QByteArray::number(right) +
         '\r';
}

QByteArray encodeReadEncoders() { return QByteArrayLiteral("e\r"); }
QByteArray encodeResetEncoders() { return QByteArrayLiteral("r\r"); }

std::vector<Reply> ReplyParser::feed(const QByteArray& bytes) {
  std::vector<Reply> out;
  for (char c : bytes) {
    if (c != '\n') {
      if (line_.size() >= kMaxLine) {
        overlong_ = true;
        line_.clear();
      }
      line_.append(c);
      continue;
    }
    QByteArray text = line_;
    line_.clear();
    if (text.endsWith('\r')) text.chop(1);
    Reply r;
    r.text = text;
    if (overlong_) {
      overlong_ = false;
      r.kind = Reply::Kind::Garbage;
    } else if (text == "OK") {
      r.kind = Reply::Kind::Ok;
    } else if (text == "Invalid Command") {
      r.kind = Reply::Kind::Invalid;
    } else {
      const QList<QByteArray> parts = text.split(' ');
      bool ok1 = false, ok2 = false;
      if (parts.size() == 2) {
        r.left = parts[0].toLongLong(&ok1);
        r.right = parts[1].toLongLong(&ok2);
        if (ok1 && ok2) r.kind = Reply::Kind::Encoders;
      } else if (parts.size() == 1) {
        r.left = parts[0].toLongLong(&ok1);
        if (ok1) r.kind = Reply::Kind::Number;
      }
    }
    out.push_back(r);
  }
  return out;
}

std::vector<CommandLine> CommandParser::feed(const QByteArray& bytes) {
  std::vector<CommandLine> out;
  for (char c : bytes) {
    if (c != '\r') {
      if (line_.size() < kMaxLine) line_.append(c);
      continue;
    }
    CommandLine cmd;
    const QByteArray text = line_.trimmed();
    line_.clear();
    if (text.isEmpty()) continue;
    cmd.letter = text[0];
    cmd.wellFormed = true;
    const QList<QByteArray> parts = text.mid(1).simplified().split(' ');
    for (const QByteArray& p : parts) {
      if (p.isEmpty()) continue;
      bool ok = false;
      // `u` takes Kp:Kd:Ki:Ko; keep it whole as "well formed" without numbers.
      const long long v = p.toLongLong(&ok);
      if (ok)
        cmd.args.push_back(v);
      else if (cmd.letter != 'u')
        cmd.wellFormed = false;
    }
    out.push_back(cmd);
  }
  return out;
}

}  // namespace retrace::hw::serial::arduino
