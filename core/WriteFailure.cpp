#include "core/WriteFailure.h"

#include <QCoreApplication>
#include <QFileDevice>
#include <cerrno>
#include <cstring>

namespace retrace {

bool isDiskFull(int errorNumber) {
#ifdef EDQUOT
  if (errorNumber == EDQUOT) return true;
#endif
  return errorNumber == ENOSPC;
}

QString writeFailureReason(const QFileDevice& file, int errorNumber) {
  if (isDiskFull(errorNumber)) return QCoreApplication::translate("WriteFailure", "disk full");
  if (file.error() != QFileDevice::NoError && file.error() != QFileDevice::UnspecifiedError &&
      file.errorString() != QLatin1String("Unknown error")) {
    return file.errorString();
  }
  if (errorNumber != 0) return QString::fromLocal8Bit(std::strerror(errorNumber));
  return QCoreApplication::translate("WriteFailure", "the data could not be written");
}

}  // namespace retrace
