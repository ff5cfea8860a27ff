#pragma once

#include "hardware/serial/Create2Protocol.h"
#include "hardware/serial/emulators/FirmwareEmulator.h"

namespace retrace::hw::serial {

/// Create 2 firmware: OI modes (Start, Safe, Full, Stop OI), Drive and Drive Direct (refused
/// outside Safe/Full), Stream and Pause/Resume of packets 7, 35, 43 and 44 every 15 ms. A wheel
/// drop stops the wheels and falls back to Passive, as the robot does.
class Create2Emulator final : public FirmwareEmulator {
  Q_OBJECT

 public:
  explicit Create2Emulator(const Pose2D& start = {}, QObject* parent = nullptr);
  create2::OiMode mode() const { return mode_; }

 protected:
  void onReceived(const QByteArray& bytes) override;
  void onTick() override;
  void onPlugIn() override;
  QByteArray headerBytes() const override;
  QByteArray oversized(const QByteArray& frame) const override;

 private:
  void execute();

  QByteArray input_;
  create2::OiMode mode_ = create2::OiMode::Off;
  std::vector<std::uint8_t> stream_;
  bool streaming_ = false;
  double lastFrame_s_ = 0.0;
};

}  // namespace retrace::hw::serial
