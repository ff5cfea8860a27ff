#pragma once

#include <QByteArray>
#include <QString>
#include <QtGlobal>
#include <optional>

namespace retrace {

/// The largest files Retrace reads, by kind. A file beyond its limit is refused before it is read,
/// with its size and the limit; docs/route-format.md, docs/world-format.md and
/// docs/command-line.md quote them.
namespace input_limits {
inline constexpr qint64 kMiB = 1024 * 1024;
inline constexpr qint64 kRouteJsonBytes = 64 * kMiB;          ///< route.json
inline constexpr qint64 kWorldJsonBytes = 16 * kMiB;          ///< a world file
inline constexpr qint64 kCalibrationBytes = 1 * kMiB;         ///< a --camera calibration file
inline constexpr qint64 kFeatureCacheBytes = 64 * kMiB;       ///< a feature cache file as stored
inline constexpr qint64 kFeatureCacheTextBytes = 256 * kMiB;  ///< ... once decompressed
inline constexpr qint64 kImageBytes = 256 * kMiB;             ///< an image file (PNG, JPEG, ...)
inline constexpr qint64 kSmallJsonBytes = 16 * kMiB;          ///< dataset.json, report.json
inline constexpr qint64 kTableBytes = 256 * kMiB;             ///< CSV and text tables of datasets
}  // namespace input_limits

/// Reads a whole user-supplied file of at most `maxBytes`. Only a regular file is read: a FIFO,
/// a folder, a device or a socket is refused without blocking (the file is opened non-blocking
/// and checked with fstat before anything is read), and so is a file larger than `maxBytes`,
/// before it is read and again if it grows while being read. Symbolic links are followed.
///
/// On failure returns nothing and sets `*problem` to one line that does not name the file (the
/// caller names it, as its messages do), e.g. "does not exist", "is a FIFO (named pipe), not a
/// regular file" or "is too large (3221225472 bytes; at most 268435456)".
std::optional<QByteArray> readInputFile(const QString& path, qint64 maxBytes, QString* problem);

/// Where `path` leads when that is outside `folder`: every symbolic link of both resolved (a
/// path that does not exist yet resolves as far as it exists), a path inside `folder` gives
/// nothing. Route folders confine the files they name with it (a link to /etc/passwd is refused).
std::optional<QString> pathOutsideFolder(const QString& path, const QString& folder);

}  // namespace retrace
