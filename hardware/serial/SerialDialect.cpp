#include "hardware/serial/SerialDialect.h"

#include <QCoreApplication>

namespace retrace::hw::serial {

void reportBadData(int badChecksums, int skippedBytes, int* reported,
                   std::vector<SerialEvent>* events) {
  const int bad = badChecksums + skippedBytes;
  if (bad == *reported) return;
  SerialEvent e;
  e.kind = SerialEvent::Kind::BadData;
  e.message =
      QCoreApplication::translate("SerialDialect", "%1 bad checksums, %2 bytes skipped so far")
          .arg(badChecksums)
          .arg(skippedBytes);
  events->push_back(e);
  *reported = bad;
}

}  // namespace retrace::hw::serial
