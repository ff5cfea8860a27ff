#pragma once

#include <QByteArray>
#include <QString>
#include <QtGlobal>
#include <optional>

namespace cv {
class FileNode;
class FileStorage;
}  // namespace cv

namespace retrace {

/// The deepest nesting accepted in a file read with cv::FileStorage (a calibration file, a
/// feature cache file). Files Retrace and OpenCV write are at most 4 deep (7 as estimated by
/// nestingProblem); OpenCV's parsers recurse once per level and overflow the stack on deep files.
inline constexpr int kMaxFileStorageDepth = 32;
/// The most opening brackets ('[', '{') and XML elements accepted in such a file: a calibration
/// file has about 15, a feature cache file 2. Counted wherever they are, even inside strings, so
/// this bounds the parsers' recursion whatever the file's quoting.
inline constexpr int kMaxFileStorageOpenings = 256;

/// Why the YAML, JSON or XML text `text` may nest deeper than `maxDepth`, or open more than
/// `maxOpenings` brackets or elements; nothing when it does not. The scan over-estimates: flow
/// brackets count wherever they are (strings and comments too), each YAML indentation level and
/// each "- " or "? " indicator counts as two levels (a mapping and a sequence), and XML start tags
/// count in comments too. Valid files are far below the bounds.
std::optional<QString> nestingProblem(const QByteArray& text, int maxDepth = kMaxFileStorageDepth,
                                      int maxOpenings = kMaxFileStorageOpenings);

/// `bytes` decompressed when they are gzip data (magic 1f 8b), else unchanged; nothing and
/// `*problem` when the data is damaged or decompresses to more than `maxBytes`. With `stopAfter`,
/// decompression stops as soon as the text holds it, and what came so far is returned (the rest
/// of the data is neither unpacked nor checked).
std::optional<QByteArray> gunzipIfCompressed(const QByteArray& bytes, qint64 maxBytes,
                                             QString* problem, const char* stopAfter = nullptr);

/// Opens `fs` for reading the contents `bytes` of a file (YAML, XML or JSON, plain or gzip), after
/// gunzipIfCompressed (at most `maxTextBytes`) and nestingProblem: the only way Retrace hands user
/// files to cv::FileStorage. False and `*problem` (one line, not naming the file) when refused or
/// when OpenCV cannot parse it.
bool openFileStorage(cv::FileStorage& fs, const QByteArray& bytes, qint64 maxTextBytes,
                     QString* problem);

/// Whether `node` is a one-channel !!opencv-matrix of 1 to `maxRows` × 1 to `maxCols` whose `data`
/// holds exactly rows × cols numbers. Check it before `node >> mat`: OpenCV's reader allocates
/// and reads rows × cols × channels of `dt` as the file gives them, so a crafted header (a cols of
/// null, a dt of "1000000d") asks for gigabytes or reads without end.
bool isPlainMatrix(const cv::FileNode& node, int maxRows, int maxCols);

}  // namespace retrace
