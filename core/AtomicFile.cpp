#include "core/AtomicFile.h"

#include <QCoreApplication>
#include <QSaveFile>

namespace retrace {

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error) {
  QSaveFile file(path);
  if (file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit()) {
    return true;
  }
  const QString reason = file.errorString();
  file.cancelWriting();
  if (error) {
    *error =
        QCoreApplication::translate("AtomicFile", "%1: cannot be written: %2").arg(path, reason);
  }
  return false;
}

}  // namespace retrace
