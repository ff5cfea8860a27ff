// A per-process scratch folder for fuzz targets whose parser reads a file, not bytes.
#pragma once

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace retrace::fuzz {

/// The folder (created on first use, removed at exit; under TMPDIR in CTest).
inline QString scratchDir() {
  static QTemporaryDir dir;
  if (!dir.isValid()) {
    std::fprintf(stderr, "retrace_fuzz: cannot create a temporary folder\n");
    std::abort();
  }
  return dir.path();
}

/// Replaces the file `path` with the bytes given.
inline void writeFile(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(bytes) != bytes.size()) {
    std::fprintf(stderr, "retrace_fuzz: cannot write %s\n", qPrintable(path));
    std::abort();
  }
}

/// With RETRACE_FUZZ_VERBOSE set, says what became of an input (to check that a corpus reaches
/// the parser's deep paths: accepted, loaded from the cache, ...).
inline void note(const QString& outcome) {
  static const bool verbose = qEnvironmentVariableIsSet("RETRACE_FUZZ_VERBOSE");
  if (verbose) std::fprintf(stderr, "retrace_fuzz: %s\n", qPrintable(outcome));
}

inline QByteArray bytesOf(const std::uint8_t* data, std::size_t size) {
  return QByteArray(reinterpret_cast<const char*>(data), qsizetype(size));
}

}  // namespace retrace::fuzz
