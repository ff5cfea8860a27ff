// A file system that fails or "crashes" on demand, for the tests of atomic route saves and the
// teaching journal.
#pragma once

#include <QString>
#include <QStringList>

#include "core/route/FileSystem.h"

namespace retrace::test {

/// The local file system, with every changing operation counted and logged. With `failAt` set,
/// that operation fails (Mode::FailOne) or it and every later one fail, as if the process had
/// died there (Mode::Crash: nothing after it reaches the disk, not even the cleanup).
class ScriptedFileSystem : public route::LocalFileSystem {
 public:
  enum class Mode { FailOne, Crash };

  int failAt = -1;
  Mode mode = Mode::FailOne;
  int operations = 0;
  QStringList log;

  bool makeDirectory(const QString& path, QString* error) override {
    return step(QStringLiteral("mkdir ") + path, error) &&
           LocalFileSystem::makeDirectory(path, error);
  }
  bool writeFile(const QString& path, const QByteArray& data, QString* error) override {
    return step(QStringLiteral("write ") + path, error) &&
           LocalFileSystem::writeFile(path, data, error);
  }
  bool linkOrCopy(const QString& from, const QString& to, QString* error) override {
    return step(QStringLiteral("link ") + to, error) &&
           LocalFileSystem::linkOrCopy(from, to, error);
  }
  bool copyFile(const QString& from, const QString& to, QString* error) override {
    return step(QStringLiteral("copy ") + to, error) && LocalFileSystem::copyFile(from, to, error);
  }
  bool rename(const QString& from, const QString& to, QString* error) override {
    return step(QStringLiteral("rename ") + from + QStringLiteral(" -> ") + to, error) &&
           LocalFileSystem::rename(from, to, error);
  }
  bool removeTree(const QString& path, QString* error) override {
    return step(QStringLiteral("remove ") + path, error) &&
           LocalFileSystem::removeTree(path, error);
  }
  void syncDirectory(const QString& path) override {
    if (!crashed()) LocalFileSystem::syncDirectory(path);
  }

  bool crashed() const { return mode == Mode::Crash && failAt >= 0 && operations > failAt; }

 private:
  bool step(const QString& what, QString* error) {
    const int index = operations++;
    log << what;
    const bool fails = failAt >= 0 && (index == failAt || (mode == Mode::Crash && index > failAt));
    if (fails && error) *error = QStringLiteral("injected failure of step %1").arg(index);
    return !fails;
  }
};

}  // namespace retrace::test
