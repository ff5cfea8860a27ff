#pragma once

#include <QList>
#include <QString>

namespace retrace::hw::serial {

/// A serial port the system knows (QSerialPortInfo; pseudo-terminals are not listed).
struct SerialPortEntry {
  QString systemLocation;  ///< e.g. /dev/ttyUSB0
  QString description;
  QString manufacturer;
  QString serialNumber;
  int vendorId = -1;  ///< -1 when unknown
  int productId = -1;
};

QList<SerialPortEntry> availableSerialPorts();

}  // namespace retrace::hw::serial
