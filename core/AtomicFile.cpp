#include "core/AtomicFile.h"

#include <QCoreApplication>
#include <QSaveFile>
#include <cerrno>

#include "core/WriteFailure.h"

namespace retrace {

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error,
                         bool* diskFull) {
  QSaveFile file(path);
  errno = 0;
  if (file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit()) {
    return true;
  }
  const int errorNumber = errno;
  const QString reason = writeFailureReason(file, errorNumber);
  if (diskFull) *diskFull = isDiskFull(errorNumber);
  file.cancelWriting();
  if (error) {
    *error =
        QCoreApplication::translate("AtomicFile", "%1: cannot be written: %2").arg(path, reason);
  }
  return false;
}

}  // namespace retrace
