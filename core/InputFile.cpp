#include "core/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <cerrno>
#include <cstring>

namespace retrace {

namespace {

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are InputFile::tr("...").
struct InputFile {
  Q_DECLARE_TR_FUNCTIONS(InputFile)
};

/// Closes a descriptor when it goes out of scope.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

QString openProblem(int error) {
  switch (error) {
    case ENOENT:
      return InputFile::tr("does not exist");
    case ENOTDIR:
      return InputFile::tr("does not exist (a part of its path is not a folder)");
    case EACCES:
    case EPERM:
      return InputFile::tr("cannot be read: permission denied");
    case ELOOP:
      return InputFile::tr("cannot be read: too many levels of symbolic links");
    default:
      return InputFile::tr("cannot be read: %1").arg(QString::fromLocal8Bit(std::strerror(error)));
  }
}

/// Why a file of mode `mode` is not read; empty for a regular file.
QString typeProblem(mode_t mode) {
  if (S_ISREG(mode)) return QString();
  if (S_ISFIFO(mode)) return InputFile::tr("is a FIFO (named pipe), not a regular file");
  if (S_ISDIR(mode)) return InputFile::tr("is a folder, not a regular file");
  if (S_ISCHR(mode) || S_ISBLK(mode)) return InputFile::tr("is a device, not a regular file");
  if (S_ISSOCK(mode)) return InputFile::tr("is a socket, not a regular file");
  return InputFile::tr("is not a regular file");
}

QString tooLarge(qint64 size, qint64 maxBytes) {
  return InputFile::tr("is too large (%1 bytes; at most %2)").arg(size).arg(maxBytes);
}

}  // namespace

std::optional<QByteArray> readInputFile(const QString& path, qint64 maxBytes, QString* problem) {
  auto fail = [&](const QString& why) -> std::optional<QByteArray> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  if (path.isEmpty()) return fail(InputFile::tr("does not exist (the path is empty)"));
  const QByteArray native = QFile::encodeName(path);
  // Non-blocking, so that opening a FIFO returns at once instead of waiting for a writer.
  Descriptor fd(::open(native.constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) return fail(openProblem(errno));
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0) return fail(openProblem(errno));
  if (const QString why = typeProblem(status.st_mode); !why.isEmpty()) return fail(why);
  if (qint64(status.st_size) > maxBytes) return fail(tooLarge(qint64(status.st_size), maxBytes));

  QByteArray bytes;
  bytes.resize(qsizetype(status.st_size));
  qint64 used = 0;
  for (;;) {
    if (used == bytes.size()) {
      // The file may have grown since fstat: read on, one byte past the limit at most.
      if (used > maxBytes) return fail(tooLarge(used, maxBytes));
      bytes.resize(qsizetype(std::min<qint64>(maxBytes + 1, std::max<qint64>(used * 2, 4096))));
    }
    const ssize_t n = ::read(fd.get(), bytes.data() + used, size_t(bytes.size() - used));
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(openProblem(errno));
    }
    if (n == 0) break;
    used += n;
  }
  if (used > maxBytes) return fail(tooLarge(used, maxBytes));
  bytes.resize(qsizetype(used));
  return bytes;
}

std::optional<QString> pathOutsideFolder(const QString& path, const QString& folder) {
  const QString root = QFileInfo(folder).canonicalFilePath();
  // The nearest part of `path` that exists, resolved, and the rest of it as written. A dangling
  // link is followed by hand: canonicalFilePath() gives nothing for it.
  QString existing = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
  QString rest;
  for (int links = 0; !QFileInfo::exists(existing) && links < 40;) {
    const QFileInfo info(existing);
    if (info.isSymLink()) {
      existing = QDir::cleanPath(QDir(info.path()).absoluteFilePath(info.symLinkTarget()));
      ++links;
      continue;
    }
    if (info.path() == existing) break;
    rest = QLatin1Char('/') + info.fileName() + rest;
    existing = info.path();
  }
  const QString canonical = QFileInfo(existing).canonicalFilePath();
  const QString resolved = canonical.isEmpty() ? QString() : QDir::cleanPath(canonical + rest);
  if (!root.isEmpty() && (resolved == root || resolved.startsWith(root + QLatin1Char('/')))) {
    return std::nullopt;
  }
  return resolved.isEmpty() ? path : resolved;
}

}  // namespace retrace
