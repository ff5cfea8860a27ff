#include "core/route/FileSystem.h"

#include <QCoreApplication>
#include <QFile>
#include <QSaveFile>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/WriteFailure.h"

#ifdef Q_OS_UNIX
#include <fcntl.h>
#include <unistd.h>
#endif

namespace retrace::route {

namespace fs = std::filesystem;

namespace {

fs::path toPath(const QString& path) {
#ifdef Q_OS_WIN
  return fs::path(path.toStdWString());
#else
  return fs::path(QFile::encodeName(path).toStdString());
#endif
}

bool fail(QString* error, const QString& reason) {
  if (error) *error = reason;
  return false;
}

bool fail(QString* error, const std::error_code& code) {
  return fail(error, QString::fromLocal8Bit(code.message()));
}

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(FileSystem)
};

}  // namespace

FileSystem& FileSystem::local() {
  static LocalFileSystem instance;
  return instance;
}

bool LocalFileSystem::makeDirectory(const QString& path, QString* error) {
  std::error_code code;
  if (fs::create_directory(toPath(path), code)) return true;
  if (code) return fail(error, code);
  return fail(error, Tr::tr("it already exists"));
}

bool LocalFileSystem::writeFile(const QString& path, const QByteArray& data, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail(error, file.errorString());
  errno = 0;
  // "disk full" for ENOSPC, never Qt's "Unknown error" (writeFailureReason).
  if (file.write(data) != data.size() || !file.flush()) {
    const QString reason = writeFailureReason(file, errno);
    file.cancelWriting();
    return fail(error, reason);
  }
#ifdef Q_OS_UNIX
  if (::fsync(file.handle()) != 0) {
    const QString reason = writeFailureReason(file, errno);
    file.cancelWriting();
    return fail(error, reason);
  }
#endif
  errno = 0;
  if (!file.commit()) return fail(error, writeFailureReason(file, errno));
  return true;
}

bool LocalFileSystem::linkOrCopy(const QString& from, const QString& to, QString* error) {
  std::error_code code;
  if (fs::exists(toPath(to), code)) return fail(error, Tr::tr("the destination already exists"));
  fs::create_hard_link(toPath(from), toPath(to), code);
  if (!code) return true;
  // No hard links here (another device, a FAT stick): copy the bytes durably instead.
  return LocalFileSystem::copyFile(from, to, error);
}

bool LocalFileSystem::copyFile(const QString& from, const QString& to, QString* error) {
  std::error_code code;
  if (fs::exists(toPath(to), code)) return fail(error, Tr::tr("the destination already exists"));
  QFile source(from);
  if (!source.open(QIODevice::ReadOnly)) return fail(error, source.errorString());
  const QByteArray data = source.readAll();
  if (source.error() != QFileDevice::NoError) return fail(error, source.errorString());
  return LocalFileSystem::writeFile(to, data, error);
}

bool LocalFileSystem::rename(const QString& from, const QString& to, QString* error) {
  std::error_code code;
  // POSIX rename() silently replaces an empty directory; never replace anything.
  if (fs::exists(toPath(to), code)) return fail(error, Tr::tr("the destination already exists"));
  fs::rename(toPath(from), toPath(to), code);
  if (code) return fail(error, code);
  return true;
}

bool LocalFileSystem::removeTree(const QString& path, QString* error) {
  std::error_code code;
  fs::remove_all(toPath(path), code);
  if (code) return fail(error, code);
  return true;
}

void LocalFileSystem::syncDirectory(const QString& path) {
#ifdef Q_OS_UNIX
  const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
#else
  Q_UNUSED(path);
#endif
}

}  // namespace retrace::route
