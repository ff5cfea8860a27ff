#include "hardware/serial/SerialFrameParser.h"

#include <cstdint>

namespace retrace::hw::serial {

void SerialFrameParser::feedFrames(const QByteArray& bytes,
                                   const std::function<bool(QByteArrayView payload)>& take) {
  const QByteArrayView header = format_.header;
  const qsizetype headerSize = header.size();
  buffer_.append(bytes);
  qsizetype pos = 0;
  // A bad frame is skipped by its header: the search for the next one starts after it.
  const auto skipHeader = [&] {
    skippedBytes_ += int(headerSize);
    pos += headerSize;
  };
  while (true) {
    const qsizetype start = buffer_.indexOf(header, pos);
    if (start < 0) {
      // Keep a trailing first header byte: it may be the start of the next header. That is so
      // even when it is the checksum of the frame just taken (the count of skipped bytes then
      // dips by one until it is skipped); kept as the Kobuki parser has always done it.
      const qsizetype keep = headerSize > 1 && buffer_.endsWith(header[0]) ? 1 : 0;
      skippedBytes_ += int(buffer_.size() - keep - pos);
      pos = buffer_.size() - keep;
      break;
    }
    skippedBytes_ += int(start - pos);
    pos = start;
    if (buffer_.size() - pos < headerSize + 1) break;
    const int length = std::uint8_t(buffer_[pos + headerSize]);
    if (length < format_.minLength || length > format_.maxLength) {
      skipHeader();
      continue;
    }
    const qsizetype frameSize = headerSize + 1 + length + 1;
    if (buffer_.size() - pos < frameSize) break;
    const QByteArrayView frame = QByteArrayView(buffer_).sliced(pos, frameSize);
    if (!format_.checksumOk(frame)) {
      ++badChecksums_;
      skipHeader();
      continue;
    }
    if (!take(frame.sliced(headerSize + 1, length))) {
      skipHeader();
      continue;
    }
    pos += frameSize;
  }
  buffer_.remove(0, pos);
}

}  // namespace retrace::hw::serial
