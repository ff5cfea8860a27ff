#include "hardware/serial/SerialPorts.h"

#include <QSerialPortInfo>

namespace retrace::hw::serial {

QList<SerialPortEntry> availableSerialPorts() {
  QList<SerialPortEntry> out;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    SerialPortEntry e;
    e.systemLocation = info.systemLocation();
    e.description = info.description();
    e.manufacturer = info.manufacturer();
    e.serialNumber = info.serialNumber();
    if (info.hasVendorIdentifier()) e.vendorId = info.vendorIdentifier();
    if (info.hasProductIdentifier()) e.productId = info.productIdentifier();
    out.append(e);
  }
  return out;
}

}  // namespace retrace::hw::serial
