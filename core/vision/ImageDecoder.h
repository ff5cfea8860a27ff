#pragma once

#include <QByteArray>
#include <QString>
#include <opencv2/core/mat.hpp>
#include <optional>

namespace retrace::vision {

/// The largest image Retrace decodes: at most kMaxImageSide pixels wide and high and at most
/// kMaxImagePixels in all (50 megapixels: 150 MB as 8-bit colour). Larger images are refused from
/// their header, before anything is allocated for them.
inline constexpr int kMaxImageSide = 20000;
inline constexpr qint64 kMaxImagePixels = 50'000'000;

/// An image file's format and size, as its header states them.
struct ImageHeader {
  const char* format = "";  ///< "PNG", "JPEG", "BMP", "TIFF", "WebP", "PNM", "Sun raster"
  qint64 width = 0;
  qint64 height = 0;
};

/// Reads the size from the header of a PNG, JPEG (its SOF marker), BMP, TIFF (first page), WebP,
/// PNM/PAM/PFM or Sun raster image; nothing when `bytes` is none of these or the header is cut
/// short. Nothing is decoded.
std::optional<ImageHeader> readImageHeader(const QByteArray& bytes);

/// Decodes an image held in memory (cv::imdecode with `imreadFlags`) after checking its header:
/// a format readImageHeader does not know, or an image beyond kMaxImageSide or kMaxImagePixels, is
/// refused without being decoded. An empty Mat and `*problem` (one line that does not name the
/// file, e.g. "a PNG image of 20000×20000 pixels is too large (...)") when it is refused or does
/// not decode.
cv::Mat decodeImage(const QByteArray& bytes, int imreadFlags, QString* problem);

/// Reads an image file through readInputFile (a regular file of at most
/// input_limits::kImageBytes) and decodes it with decodeImage. `*problem` as theirs.
cv::Mat readImageFile(const QString& path, int imreadFlags, QString* problem,
                      QByteArray* fileBytes = nullptr);

}  // namespace retrace::vision
