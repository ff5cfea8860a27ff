#pragma once

#include <QByteArray>
#include <QByteArrayView>
#include <functional>

namespace retrace::hw::serial {

/// How one dialect frames its bytes. Both the Create 2's sensor stream and the Kobuki's frames
/// are `[header][length][payload: length bytes][checksum]`, the length one byte right after the
/// header; they differ in the header, the lengths they allow and the checksum.
struct SerialFrameFormat {
  /// The bytes that open a frame: one or two. Static storage (a literal).
  QByteArrayView header;
  /// A length outside [minLength, maxLength] is no frame: the parser resynchronises as soon as
  /// it reads the length, without waiting for the rest.
  int minLength = 0;
  int maxLength = 255;
  /// Whether a whole frame, header to checksum byte, checks out; false counts as a bad checksum.
  bool (*checksumOk)(QByteArrayView frame) = nullptr;
};

/// Splits a byte stream into frames of one SerialFrameFormat; the one frame parser of the serial
/// dialects that frame their bytes (create2::StreamParser, kobuki::FrameParser). Bytes before a
/// header are skipped. A frame with a bad length, a bad checksum or a payload its reader refuses
/// is skipped by its header, and the parser resynchronises on the next header. Bytes that may
/// begin a frame are held back for the next feed (at most one frame).
class SerialFrameParser {
 public:
  explicit SerialFrameParser(const SerialFrameFormat& format) : format_(format) {}

  /// Appends `bytes`, then hands the payload of each checked frame (the bytes between the length
  /// and the checksum; valid during the call only) to `take`, in order. When `take` returns
  /// false, the frame is garbage: it is skipped by its header, as a bad frame.
  void feedFrames(const QByteArray& bytes, const std::function<bool(QByteArrayView payload)>& take);
  void reset() { buffer_.clear(); }
  int badChecksums() const { return badChecksums_; }
  int skippedBytes() const { return skippedBytes_; }
  /// Bytes held back waiting for the rest of a frame; bounded by the longest frame.
  qsizetype bufferedBytes() const { return buffer_.size(); }

 private:
  SerialFrameFormat format_;
  QByteArray buffer_;
  int badChecksums_ = 0;
  int skippedBytes_ = 0;
};

}  // namespace retrace::hw::serial
