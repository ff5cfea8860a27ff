// Crafted input files of issue 14 (deep nesting, lying image headers, FIFOs, sparse files),
// built at test time so that the big ones need not be checked in.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <QByteArray>
#include <QFile>
#include <QString>

#include "tests/support/RetraceProcess.h"

namespace retrace::test {

/// A checked-in reproducer, e.g. "feature-cache/nested-50000.yml.gz" (tests/data/reproducers/).
inline QString reproducerFile(const QString& name) {
  return sourceDir() + QStringLiteral("/tests/data/reproducers/") + name;
}

/// `data` as one gzip member, as cv::FileStorage writes *.gz files.
inline QByteArray gzip(const QByteArray& data) {
  z_stream s{};
  if (deflateInit2(&s, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) return {};
  QByteArray out(qsizetype(deflateBound(&s, uLong(data.size()))), '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.constData()));
  s.avail_in = uInt(data.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = uInt(out.size());
  const int status = deflate(&s, Z_FINISH);
  out.resize(qsizetype(s.total_out));
  deflateEnd(&s);
  return status == Z_STREAM_END ? out : QByteArray();
}

/// The first bytes of a PNG whose header (IHDR, with a correct CRC) claims `width`×`height`
/// 8-bit grey pixels, followed by a scrap of image data: a decoder that trusts the header
/// allocates width × height bytes before it notices the data is missing.
inline QByteArray pngHeader(quint32 width, quint32 height) {
  auto be32 = [](quint32 v) {
    const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    return QByteArray(b, 4);
  };
  auto chunk = [&](const QByteArray& type, const QByteArray& body) {
    const QByteArray typed = type + body;
    const auto crc =
        quint32(crc32(0, reinterpret_cast<const Bytef*>(typed.constData()), uInt(typed.size())));
    return be32(quint32(body.size())) + typed + be32(crc);
  };
  QByteArray ihdr = be32(width) + be32(height);
  ihdr += QByteArray("\x08\x00\x00\x00\x00", 5);  // 8 bits, grey, deflate, no filter, no interlace
  return QByteArray("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
         chunk("IDAT", QByteArray::fromHex("789c6300000000010001")) + chunk("IEND", {});
}

/// A JPEG start whose SOF0 marker claims `width`×`height` pixels.
inline QByteArray jpegHeader(quint16 width, quint16 height) {
  QByteArray b = QByteArray::fromHex("ffd8ffe000104a46494600010100000100010000");  // SOI, APP0
  b += QByteArray::fromHex("ffc0000b08");  // SOF0, length 11, 8 bits
  b += char(height >> 8);
  b += char(height);
  b += char(width >> 8);
  b += char(width);
  b += QByteArray::fromHex("01011100ffd9");  // one component, then EOI
  return b;
}

/// A named pipe at `path` (nothing writes to it: a reader that opens it blocking hangs).
inline bool makeFifo(const QString& path) {
  return ::mkfifo(QFile::encodeName(path).constData(), 0600) == 0;
}

/// A sparse file of `size` bytes that takes no room on the disk.
inline bool makeSparseFile(const QString& path, qint64 size) {
  const int fd = ::open(QFile::encodeName(path).constData(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) return false;
  const bool ok = ::ftruncate(fd, off_t(size)) == 0;
  ::close(fd);
  return ok;
}

inline bool writeBytes(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly | QIODevice::Truncate) && file.write(bytes) == bytes.size();
}

}  // namespace retrace::test
