#pragma once
// The dialect of each serial robot as the tests configure it (the Arduino base: 1000 ticks per
// metre, 0.3 m between the wheels), shared by the codec tests and the pty link checks.

#include <QString>
#include <memory>

#include "hardware/serial/ArduinoDialect.h"
#include "hardware/serial/Create2Dialect.h"
#include "hardware/serial/KobukiDialect.h"

namespace retrace::test {

inline std::unique_ptr<hw::serial::SerialDialect> dialectFor(const QString& protocol) {
  using namespace retrace::hw::serial;
  if (protocol == "create2") return std::make_unique<Create2Dialect>();
  if (protocol == "kobuki") return std::make_unique<KobukiDialect>();
  ArduinoBaseSettings base;
  base.ticks_per_m = 1000;
  base.base_m = 0.3;
  return std::make_unique<ArduinoDialect>(base);
}

}  // namespace retrace::test
