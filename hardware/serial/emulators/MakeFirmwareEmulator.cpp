#include "hardware/serial/emulators/ArduinoEmulator.h"
#include "hardware/serial/emulators/Create2Emulator.h"
#include "hardware/serial/emulators/FirmwareEmulator.h"
#include "hardware/serial/emulators/KobukiEmulator.h"

namespace retrace::hw::serial {

std::unique_ptr<FirmwareEmulator> makeFirmwareEmulator(const QString& protocol, const Pose2D& start,
                                                       QObject* parent) {
  if (protocol == QLatin1String("create2")) return std::make_unique<Create2Emulator>(start, parent);
  if (protocol == QLatin1String("kobuki")) return std::make_unique<KobukiEmulator>(start, parent);
  if (protocol == QLatin1String("arduino"))
    return std::make_unique<ArduinoEmulator>(start, ArduinoEmulatorSettings{}, parent);
  return nullptr;
}

}  // namespace retrace::hw::serial
