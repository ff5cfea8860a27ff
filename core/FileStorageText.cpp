#include "core/FileStorageText.h"

#include <zlib.h>

#include <QCoreApplication>
#include <opencv2/core.hpp>
#include <vector>

namespace retrace {

namespace {

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are FileStorageText::tr("...").
struct FileStorageText {
  Q_DECLARE_TR_FUNCTIONS(FileStorageText)
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// The scan's state: its position and what it has counted.
struct Scan {
  const QByteArray& text;
  int maxDepth;
  int maxOpenings;
  int line = 1;
  int openings = 0;

  std::optional<QString> tooDeep(int depth) const {
    if (depth <= maxDepth) return std::nullopt;
    return FileStorageText::tr("nested too deeply: more than %1 levels by line %2")
        .arg(maxDepth)
        .arg(line);
  }
  std::optional<QString> opened() {
    if (++openings <= maxOpenings) return std::nullopt;
    return FileStorageText::tr("holds more than %1 opening brackets or XML elements (by line %2)")
        .arg(maxOpenings)
        .arg(line);
  }
};

std::optional<QString> scanXml(Scan& scan) {
  const QByteArray& t = scan.text;
  int depth = 0;
  for (qsizetype i = 0; i < t.size(); ++i) {
    const char c = t[i];
    const char next = i + 1 < t.size() ? t[i + 1] : '\0';
    if (c == '\n') ++scan.line;
    if (c == '<' && next == '/') {
      depth = std::max(0, depth - 1);
    } else if (c == '<' && next != '?' && next != '!') {
      if (auto problem = scan.tooDeep(++depth)) return problem;
      if (auto problem = scan.opened()) return problem;
    } else if (c == '/' && next == '>') {
      depth = std::max(0, depth - 1);
    }
  }
  return std::nullopt;
}

std::optional<QString> scanYamlOrJson(Scan& scan) {
  const QByteArray& t = scan.text;
  std::vector<qsizetype> indents;  // the indentation of the enclosing block lines
  int flow = 0;                    // open brackets, never below 0
  qsizetype i = 0;
  while (i < t.size()) {
    // One line: its indentation, its "- " and "? " indicators, then its brackets.
    qsizetype indent = 0;
    while (i < t.size() && isBlank(t[i])) ++i, ++indent;
    int indicators = 0;
    while (i < t.size() && (t[i] == '-' || t[i] == '?') &&
           (i + 1 == t.size() || isBlank(t[i + 1]) || t[i + 1] == '\n')) {
      ++indicators;
      ++i;
      while (i < t.size() && isBlank(t[i])) ++i;
    }
    // Blank and comment lines leave the levels as they are. Inside brackets a line only adds a
    // level: a less indented line there may be the content of a flow collection or a string.
    const bool content = i < t.size() && t[i] != '\n' && t[i] != '#';
    if (content || indicators > 0) {
      if (flow == 0) {
        while (!indents.empty() && indents.back() >= indent) indents.pop_back();
      }
      if (indents.empty() || indents.back() < indent) indents.push_back(indent);
    }
    const int block = 2 * int(indents.size()) + 2 * indicators;
    if (auto problem = scan.tooDeep(block + flow)) return problem;
    for (; i < t.size() && t[i] != '\n'; ++i) {
      const char c = t[i];
      if (c == '[' || c == '{') {
        if (auto problem = scan.opened()) return problem;
        if (auto problem = scan.tooDeep(block + ++flow)) return problem;
      } else if (c == ']' || c == '}') {
        flow = std::max(0, flow - 1);
      }
    }
    if (i < t.size()) {  // the newline
      ++i;
      ++scan.line;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<QString> nestingProblem(const QByteArray& text, int maxDepth, int maxOpenings) {
  Scan scan{text, maxDepth, maxOpenings};
  qsizetype first = 0;
  while (first < text.size() && (isBlank(text[first]) || text[first] == '\n')) ++first;
  if (first < text.size() && text[first] == '<') return scanXml(scan);
  return scanYamlOrJson(scan);
}

std::optional<QByteArray> gunzipIfCompressed(const QByteArray& bytes, qint64 maxBytes,
                                             QString* problem, const char* stopAfter) {
  if (!bytes.startsWith("\x1f\x8b")) return bytes;
  auto fail = [&](const QString& why) -> std::optional<QByteArray> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  z_stream stream{};
  if (inflateInit2(&stream, 15 + 16) != Z_OK) {  // 16: gzip only
    return fail(FileStorageText::tr("cannot be decompressed (zlib cannot start)"));
  }
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.constData()));
  stream.avail_in = uInt(bytes.size());
  QByteArray out;
  int status = Z_OK;
  while (status == Z_OK) {
    if (qint64(out.size()) > maxBytes) break;
    const qsizetype used = out.size();
    // Small steps when only a beginning is wanted, else growing ones.
    const qint64 step =
        stopAfter ? 4096 : std::max<qint64>(qint64(used), qint64(bytes.size()) * 4 + 4096);
    const qsizetype chunk = qsizetype(std::min<qint64>(maxBytes + 1 - used, step));
    if (chunk <= 0) break;
    out.resize(used + chunk);
    stream.next_out = reinterpret_cast<Bytef*>(out.data() + used);
    stream.avail_out = uInt(chunk);
    status = inflate(&stream, Z_NO_FLUSH);
    out.resize(used + (chunk - qsizetype(stream.avail_out)));
    if (stopAfter && out.contains(stopAfter)) {
      inflateEnd(&stream);
      return out;
    }
    if (status == Z_BUF_ERROR && stream.avail_in == 0) break;  // cut short
  }
  inflateEnd(&stream);
  if (qint64(out.size()) > maxBytes) {
    return fail(FileStorageText::tr("decompresses to more than %1 bytes").arg(maxBytes));
  }
  if (status != Z_STREAM_END) {
    return fail(FileStorageText::tr("is damaged gzip data (%1)")
                    .arg(status == Z_BUF_ERROR || status == Z_OK
                             ? FileStorageText::tr("cut short")
                             : QString::fromLatin1(stream.msg ? stream.msg : "invalid")));
  }
  return out;
}

bool openFileStorage(cv::FileStorage& fs, const QByteArray& bytes, qint64 maxTextBytes,
                     QString* problem) {
  auto fail = [&](const QString& why) {
    if (problem) *problem = why;
    return false;
  };
  const auto text = gunzipIfCompressed(bytes, maxTextBytes, problem);
  if (!text) return false;
  if (qint64(text->size()) > maxTextBytes) {
    return fail(FileStorageText::tr("is too large (%1 bytes; at most %2)")
                    .arg(text->size())
                    .arg(maxTextBytes));
  }
  if (auto why = nestingProblem(*text)) return fail(*why);
  try {
    if (!fs.open(text->toStdString(), cv::FileStorage::READ | cv::FileStorage::MEMORY)) {
      return fail(FileStorageText::tr("OpenCV cannot parse it as YAML, XML or JSON"));
    }
  } catch (const cv::Exception& ex) {
    QString what = QString::fromStdString(ex.err).simplified();
    if (what.size() > 80) what = what.left(80) + QStringLiteral("…");
    return fail(FileStorageText::tr("OpenCV cannot parse it as YAML, XML or JSON (%1)").arg(what));
  }
  return true;
}

bool isPlainMatrix(const cv::FileNode& node, int maxRows, int maxCols) {
  if (!node.isMap()) return false;
  const cv::FileNode rows = node["rows"], cols = node["cols"], dt = node["dt"], data = node["data"];
  if (!rows.isInt() || !cols.isInt() || !dt.isString() || !data.isSeq()) return false;
  const int r = int(rows), c = int(cols);
  if (r < 1 || c < 1 || r > maxRows || c > maxCols || std::string(dt).size() != 1) return false;
  return data.size() == std::size_t(r) * std::size_t(c);
}

}  // namespace retrace
