#pragma once

#include <QByteArray>
#include <QString>

namespace retrace {

/// Writes `bytes` to `path` atomically (QSaveFile: a temporary renamed into place), so that a
/// reader sees the previous file or the complete new one, never half of it. False on failure with
/// *error = "PATH: cannot be written: REASON" (REASON "disk full" when it is, and then *diskFull
/// is set). Route storage, which must also be durable (fsync) and observable step by step, uses
/// route::FileSystem instead.
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error,
                         bool* diskFull = nullptr);

}  // namespace retrace
