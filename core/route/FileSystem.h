#pragma once

#include <QByteArray>
#include <QString>

namespace retrace::route {

/// The file operations that change a route on disk. Route saving, the journal and the feature
/// cache go through this interface, so the order of their steps is explicit and another
/// implementation can observe or interrupt it (a read-only medium, a disk that fills up, or a
/// crash half-way). Each operation returns false and sets `error` to the reason on failure.
class FileSystem {
 public:
  virtual ~FileSystem() = default;

  /// The real, local file system.
  static FileSystem& local();

  /// Creates one directory; its parent must exist and the path must not.
  virtual bool makeDirectory(const QString& path, QString* error) = 0;
  /// Writes a whole file atomically and durably: a reader sees the old file or the complete new
  /// one, and the data is on the disk (fsync) before this returns.
  virtual bool writeFile(const QString& path, const QByteArray& data, QString* error) = 0;
  /// Makes `to` a copy of the existing file `from`: a hard link where the file system allows
  /// one, a durable copy otherwise. `to` must not exist. Only for files whose other name is
  /// about to go away (the previous copy of a route being saved again), so that no two routes
  /// share a file that a program editing it in place would change in both.
  virtual bool linkOrCopy(const QString& from, const QString& to, QString* error) = 0;
  /// Copies the existing file `from` to `to` durably; `to` must not exist.
  virtual bool copyFile(const QString& from, const QString& to, QString* error) = 0;
  /// Renames a file or directory; `to` must not exist.
  virtual bool rename(const QString& from, const QString& to, QString* error) = 0;
  /// Removes a file or a directory with everything in it. A path that does not exist is removed.
  virtual bool removeTree(const QString& path, QString* error) = 0;
  /// Flushes a directory's entries (new names, renames) to the disk; best effort.
  virtual void syncDirectory(const QString& path) = 0;

 protected:
  FileSystem() = default;
};

/// The local file system (what FileSystem::local() returns).
class LocalFileSystem : public FileSystem {
 public:
  LocalFileSystem() = default;
  bool makeDirectory(const QString& path, QString* error) override;
  bool writeFile(const QString& path, const QByteArray& data, QString* error) override;
  bool linkOrCopy(const QString& from, const QString& to, QString* error) override;
  bool copyFile(const QString& from, const QString& to, QString* error) override;
  bool rename(const QString& from, const QString& to, QString* error) override;
  bool removeTree(const QString& path, QString* error) override;
  void syncDirectory(const QString& path) override;
};

}  // namespace retrace::route
