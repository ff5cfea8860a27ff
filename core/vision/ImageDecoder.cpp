#include "core/vision/ImageDecoder.h"

#include <QCoreApplication>
#include <opencv2/imgcodecs.hpp>

#include "core/InputFile.h"

namespace retrace::vision {

namespace {

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are ImageDecoder::tr("...").
struct ImageDecoder {
  Q_DECLARE_TR_FUNCTIONS(ImageDecoder)
};

/// Why `bytes` hold a truncated image that the decoder would read without a word (libjpeg fills a
/// JPEG cut short with grey and only warns); empty when they do not. A JPEG's last scan ends with
/// the end-of-image marker FF D9 (inside a scan an FF byte is always followed by 00 or a restart
/// marker), so a file cut anywhere after its last start-of-scan marker has no FF D9 after it.
QString truncationProblem(const QByteArray& bytes) {
  if (!bytes.startsWith("\xFF\xD8")) return {};  // not a JPEG
  const qsizetype lastScan = bytes.lastIndexOf("\xFF\xDA");
  if (lastScan < 0 || bytes.indexOf("\xFF\xD9", lastScan) < 0) {
    return ImageDecoder::tr("the JPEG file is truncated (it ends before its end-of-image marker)");
  }
  return {};
}

/// Bounds-checked big- and little-endian reads; 0 past the end (a size of 0 is refused).
class Bytes {
 public:
  explicit Bytes(const QByteArray& b) : b_(b) {}
  qint64 size() const { return b_.size(); }
  unsigned at(qint64 i) const { return i >= 0 && i < size() ? uchar(b_[qsizetype(i)]) : 0u; }
  quint32 be16(qint64 i) const { return at(i) << 8 | at(i + 1); }
  quint32 be32(qint64 i) const { return be16(i) << 16 | be16(i + 2); }
  quint32 le16(qint64 i) const { return at(i) | at(i + 1) << 8; }
  quint32 le32(qint64 i) const { return le16(i) | le16(i + 2) << 16; }
  bool startsWith(const char* magic) const { return b_.startsWith(magic); }

 private:
  const QByteArray& b_;
};

std::optional<ImageHeader> png(const Bytes& b) {
  if (b.size() < 24 || b.be32(12) != 0x49484452u) return std::nullopt;  // "IHDR"
  return ImageHeader{"PNG", b.be32(16), b.be32(20)};
}

/// The first start-of-frame marker (SOF0…SOF15 but DHT, JPG and DAC) holds the size.
std::optional<ImageHeader> jpeg(const Bytes& b) {
  qint64 i = 2;
  while (i + 9 < b.size()) {
    if (b.at(i) != 0xFF) return std::nullopt;
    const unsigned marker = b.at(i + 1);
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
      i += 2;
      continue;
    }
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      return ImageHeader{"JPEG", b.be16(i + 7), b.be16(i + 5)};
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end, or scan before a frame
    i += 2 + b.be16(i + 2);
  }
  return std::nullopt;
}

std::optional<ImageHeader> bmp(const Bytes& b) {
  if (b.size() < 26) return std::nullopt;
  if (b.le32(14) == 12) return ImageHeader{"BMP", b.le16(18), b.le16(20)};  // OS/2 core header
  const qint64 height = qint32(b.le32(22));
  return ImageHeader{"BMP", qint32(b.le32(18)), height < 0 ? -height : height};
}

std::optional<ImageHeader> tiff(const Bytes& b) {
  const bool little = b.startsWith("II");
  auto u16 = [&](qint64 i) { return little ? b.le16(i) : b.be16(i); };
  auto u32 = [&](qint64 i) { return little ? b.le32(i) : b.be32(i); };
  if (u16(2) != 42) return std::nullopt;  // not classic TIFF (BigTIFF is 43)
  const qint64 ifd = u32(4);
  const qint64 count = u16(ifd);
  if (ifd + 2 + count * 12 > b.size()) return std::nullopt;
  qint64 width = -1, height = -1;
  for (qint64 e = 0; e < count; ++e) {
    const qint64 at = ifd + 2 + e * 12;
    const quint32 tag = u16(at), type = u16(at + 2);
    if (tag != 256 && tag != 257) continue;
    const qint64 value = type == 3 ? u16(at + 8) : type == 4 ? u32(at + 8) : -1;
    (tag == 256 ? width : height) = value;
  }
  if (width < 0 || height < 0) return std::nullopt;
  return ImageHeader{"TIFF", width, height};
}

std::optional<ImageHeader> webp(const Bytes& b) {
  if (b.size() < 30 || b.be32(8) != 0x57454250u) return std::nullopt;  // "WEBP"
  switch (b.be32(12)) {
    case 0x56503820u:  // "VP8 ": key frame start code, then 14-bit sizes
      return ImageHeader{"WebP", b.le16(26) & 0x3FFF, b.le16(28) & 0x3FFF};
    case 0x5650384Cu: {  // "VP8L": 14-bit width - 1 and height - 1 after the signature byte
      const quint32 bits = b.le32(21);
      return ImageHeader{"WebP", (bits & 0x3FFF) + 1, ((bits >> 14) & 0x3FFF) + 1};
    }
    case 0x56503858u:  // "VP8X": 24-bit canvas width - 1 and height - 1
      return ImageHeader{"WebP", (b.le32(24) & 0xFFFFFF) + 1, (b.le32(27) & 0xFFFFFF) + 1};
    default:
      return std::nullopt;
  }
}

/// PNM (P1…P6), PFM (PF, Pf): width and height are the first two numbers after the magic,
/// between white space and comments. PAM (P7): the WIDTH and HEIGHT lines.
std::optional<ImageHeader> pnm(const QByteArray& bytes) {
  const QByteArray head = bytes.left(4096);
  if (head.startsWith("P7")) {
    qint64 width = -1, height = -1;
    for (const QByteArray& line : head.split('\n')) {
      const QList<QByteArray> words = line.simplified().split(' ');
      if (words.size() < 2) continue;
      bool ok = false;
      const qint64 value = words[1].toLongLong(&ok);
      if (words[0] == "WIDTH" && ok) width = value;
      if (words[0] == "HEIGHT" && ok) height = value;
      if (words[0] == "ENDHDR") break;
    }
    if (width < 0 || height < 0) return std::nullopt;
    return ImageHeader{"PNM", width, height};
  }
  qint64 numbers[2] = {-1, -1};
  int found = 0;
  qsizetype i = 2;
  while (found < 2 && i < head.size()) {
    const char c = head[i];
    if (c == '#') {
      while (i < head.size() && head[i] != '\n') ++i;
    } else if (c >= '0' && c <= '9') {
      qint64 value = 0;
      while (i < head.size() && head[i] >= '0' && head[i] <= '9' && value < (qint64(1) << 40)) {
        value = value * 10 + (head[i] - '0');
        ++i;
      }
      numbers[found++] = value;
      continue;
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\n') {
      return std::nullopt;
    }
    ++i;
  }
  if (found < 2) return std::nullopt;
  return ImageHeader{"PNM", numbers[0], numbers[1]};
}

}  // namespace

std::optional<ImageHeader> readImageHeader(const QByteArray& bytes) {
  const Bytes b(bytes);
  if (b.startsWith("\x89PNG\r\n\x1a\n")) return png(b);
  if (b.at(0) == 0xFF && b.at(1) == 0xD8) return jpeg(b);
  if (b.startsWith("BM")) return bmp(b);
  if (b.startsWith("II*") || b.startsWith("MM")) return tiff(b);
  if (b.startsWith("RIFF")) return webp(b);
  if (b.size() > 2 && b.at(0) == 'P' &&
      ((b.at(1) >= '1' && b.at(1) <= '7') || b.at(1) == 'F' || b.at(1) == 'f')) {
    return pnm(bytes);
  }
  if (b.be32(0) == 0x59A66A95u && b.size() >= 12) {
    return ImageHeader{"Sun raster", b.be32(4), b.be32(8)};
  }
  return std::nullopt;
}

cv::Mat decodeImage(const QByteArray& bytes, int imreadFlags, QString* problem) {
  auto fail = [&](const QString& why) {
    if (problem) *problem = why;
    return cv::Mat();
  };
  const auto header = readImageHeader(bytes);
  if (!header) {
    return fail(ImageDecoder::tr("not a readable image (%1 bytes; not a PNG, JPEG, BMP, TIFF, "
                                 "WebP, PNM or Sun raster file)")
                    .arg(bytes.size()));
  }
  if (header->width <= 0 || header->height <= 0) {
    return fail(ImageDecoder::tr("not a readable image (its %1 header gives a size of %2×%3)")
                    .arg(QLatin1String(header->format))
                    .arg(header->width)
                    .arg(header->height));
  }
  if (header->width > kMaxImageSide || header->height > kMaxImageSide ||
      header->width * header->height > kMaxImagePixels) {
    return fail(ImageDecoder::tr("the %1 image of %2×%3 pixels is too large (at most %4 pixels "
                                 "wide and high and %5 megapixels)")
                    .arg(QLatin1String(header->format))
                    .arg(header->width)
                    .arg(header->height)
                    .arg(kMaxImageSide)
                    .arg(kMaxImagePixels / 1'000'000));
  }
  if (const QString truncated = truncationProblem(bytes); !truncated.isEmpty()) {
    return fail(truncated);
  }
  cv::Mat image;
  try {
    const cv::Mat buffer(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.constData()));
    image = cv::imdecode(buffer, imreadFlags);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) {
    return fail(ImageDecoder::tr("not a readable image (%1 bytes; a damaged %2 file)")
                    .arg(bytes.size())
                    .arg(QLatin1String(header->format)));
  }
  return image;
}

cv::Mat readImageFile(const QString& path, int imreadFlags, QString* problem,
                      QByteArray* fileBytes) {
  auto bytes = readInputFile(path, input_limits::kImageBytes, problem);
  if (!bytes) return cv::Mat();
  cv::Mat image = decodeImage(*bytes, imreadFlags, problem);
  if (fileBytes) *fileBytes = std::move(*bytes);
  return image;
}

}  // namespace retrace::vision
