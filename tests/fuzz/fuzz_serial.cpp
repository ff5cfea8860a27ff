// retrace_fuzz_serial_<dialect>: bytes from the robot into a serial dialect's decoder, as the
// driver's worker feeds them (in chunks, a stream period apart, polling and checking timeouts
// between chunks). RETRACE_FUZZ_DIALECT names the dialect: create2, kobuki or arduino.
//
// Invariants: every event's travel and battery are finite; accepted wheel travel never implies a
// wheel faster than the dialect's plausibility limit; the frame parser holds back at most one
// frame; and the parser finds the same frames whether the bytes come at once or one by one.
#include <QByteArray>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "hardware/serial/ArduinoDialect.h"
#include "hardware/serial/ArduinoProtocol.h"
#include "hardware/serial/Create2Dialect.h"
#include "hardware/serial/Create2Protocol.h"
#include "hardware/serial/KobukiDialect.h"
#include "hardware/serial/KobukiProtocol.h"

#ifndef RETRACE_FUZZ_DIALECT
#error "define RETRACE_FUZZ_DIALECT as create2, kobuki or arduino"
#endif

namespace {

using namespace retrace::hw::serial;

#define RETRACE_FUZZ_STRINGIFY2(x) #x
#define RETRACE_FUZZ_STRINGIFY(x) RETRACE_FUZZ_STRINGIFY2(x)
constexpr const char* kDialect = RETRACE_FUZZ_STRINGIFY(RETRACE_FUZZ_DIALECT);

[[noreturn]] void violated(const char* what, double value = 0.0) {
  std::fprintf(stderr, "retrace_fuzz_serial_%s: invariant violated: %s (%g)\n", kDialect, what,
               value);
  std::abort();
}

bool is(const char* name) { return std::string_view(kDialect) == name; }

/// The dialect, its fastest plausible wheel speed (twice the robot's limit, as the drivers
/// filter) and the longest frame its parser may hold back.
struct Subject {
  std::unique_ptr<SerialDialect> dialect;
  double limit_mps = 0.0;
  qsizetype maxHeldBack = 0;
};

Subject makeSubject() {
  if (is("create2")) return {std::make_unique<Create2Dialect>(), 2 * 0.5, 2 + 120 + 1};
  if (is("kobuki")) return {std::make_unique<KobukiDialect>(), 2 * 0.7, 2 + 1 + 255 + 1};
  ArduinoBaseSettings base;
  base.ticks_per_m = 1000;
  base.base_m = 0.3;
  return {std::make_unique<ArduinoDialect>(base), 2 * base.max_wheel_mps, 64};
}

/// How many frames (or replies) the dialect's parser finds in `bytes`, given at once or one
/// byte at a time, and the most bytes it held back in between.
struct ParseCount {
  std::size_t frames = 0;
  qsizetype heldBack = 0;
};

template <class Parser>
ParseCount countFrames(const QByteArray& bytes, bool byteByByte) {
  Parser parser;
  ParseCount count;
  auto feed = [&](const QByteArray& part) {
    count.frames += parser.feed(part).size();
    count.heldBack = std::max(count.heldBack, parser.bufferedBytes());
  };
  if (byteByByte) {
    for (char c : bytes) feed(QByteArray(1, c));
  } else {
    feed(bytes);
  }
  return count;
}

ParseCount countFrames(const QByteArray& bytes, bool byteByByte) {
  if (is("create2")) return countFrames<create2::StreamParser>(bytes, byteByByte);
  if (is("kobuki")) return countFrames<kobuki::FrameParser>(bytes, byteByByte);
  return countFrames<arduino::ReplyParser>(bytes, byteByByte);
}

void checkEvents(const std::vector<SerialEvent>& events, double start_s, double now_s,
                 double limit_mps) {
  for (const SerialEvent& e : events) {
    if (!std::isfinite(e.left_m) || !std::isfinite(e.right_m)) violated("travel not finite");
    if (!std::isfinite(e.battery_pct)) violated("battery not finite", e.battery_pct);
    if (e.kind != SerialEvent::Kind::WheelTravel) continue;
    // The reading it is measured from came no earlier than the first chunk.
    const double bound = limit_mps * (now_s - start_s + 0.001) + 1e-9;
    if (std::abs(e.left_m) > bound) violated("left wheel travel faster than the limit", e.left_m);
    if (std::abs(e.right_m) > bound)
      violated("right wheel travel faster than the limit", e.right_m);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const QByteArray bytes(reinterpret_cast<const char*>(data), qsizetype(size));

  const ParseCount whole = countFrames(bytes, false);
  const ParseCount single = countFrames(bytes, true);
  if (whole.frames != single.frames)
    violated("frames differ between one feed and byte by byte", double(single.frames));
  if (whole.heldBack > makeSubject().maxHeldBack || single.heldBack > makeSubject().maxHeldBack)
    violated("the parser holds back more than a frame", double(single.heldBack));

  Subject subject = makeSubject();
  SerialDialect& dialect = *subject.dialect;
  dialect.reset();
  (void)dialect.startSequence();
  QString clamped;
  (void)dialect.driveCommand(0.2, 10.0, &clamped);
  // Chunks of 1 to 32 bytes (the size taken from the input's length, so a seed of whole frames
  // is cut differently from its mutants), one stream period apart.
  const double start_s = 100.0;
  double now_s = start_s;
  const qsizetype chunk = 1 + qsizetype(size % 32);
  std::vector<SerialEvent> events;
  for (qsizetype at = 0; at < bytes.size(); at += chunk) {
    (void)dialect.pollCommand(now_s);
    events.clear();
    dialect.consume(bytes.mid(at, chunk), now_s, &events);
    dialect.checkTimeouts(now_s, &events);
    checkEvents(events, start_s, now_s, subject.limit_mps);
    now_s += 0.015;
  }
  (void)dialect.stopCommand();
  (void)dialect.linkLostSequence();
  return 0;
}
