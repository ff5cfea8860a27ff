#include "core/StrictJson.h"

#include <QCoreApplication>
#include <QHash>
#include <QJsonDocument>
#include <QJsonParseError>
#include <vector>

#include "core/Elide.h"

namespace retrace {

namespace {

/// One open object or array while scanning, with where the scan is inside it.
struct Container {
  bool object = false;
  QHash<QString, qsizetype> keys;  ///< object: the keys seen so far, with their offsets
  QString key;                     ///< object: the key of the current value
  int index = 0;                   ///< array: the index of the current value
};

/// Walks a text that QJsonDocument has accepted, token by token, for what it lets through.
class StrictScanner {
 public:
  explicit StrictScanner(const QByteArray& text) : text_(text) {}

  /// False with *error at the first refused construct.
  bool scan(StrictJsonError* error) {
    error_ = error;
    bool expectKey = false;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '{' || c == '[') {
        if (int(stack_.size()) >= kMaxJsonDepth) {
          return refuse(pos_, QCoreApplication::translate(
                                  "StrictJson", "nested deeper than %1 objects and arrays")
                                  .arg(kMaxJsonDepth));
        }
        stack_.push_back(Container{c == '{', {}, {}, 0});
        expectKey = c == '{';
        ++pos_;
      } else if (c == '}' || c == ']') {
        stack_.pop_back();
        expectKey = false;
        ++pos_;
      } else if (c == ',') {
        if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
        expectKey = !stack_.empty() && stack_.back().object;
        ++pos_;
      } else if (c == '"') {
        const qsizetype start = pos_;
        QString value;
        if (!readString(expectKey, &value)) return false;
        if (expectKey) {
          Container& object = stack_.back();
          object.key = value;
          if (const auto first = object.keys.constFind(value); first != object.keys.constEnd()) {
            const auto [line, column] = lineAndColumn(*first);
            return refuse(
                start,
                QCoreApplication::translate("StrictJson", "duplicate key \"%1\"").arg(elide(value)),
                false,
                QCoreApplication::translate("StrictJson", " (first at line %1, column %2)")
                    .arg(line)
                    .arg(column));
          }
          object.keys.insert(value, start);
          expectKey = false;
        }
      } else {
        ++pos_;  // whitespace, ':', numbers, true, false, null
      }
    }
    return true;
  }

 private:
  /// Reads the string at pos_ (decoding it when it is a key); false at a refused character.
  bool readString(bool isKey, QString* decoded) {
    ++pos_;
    qsizetype runStart = pos_;
    const auto flushRun = [&] {
      if (isKey) decoded->append(QString::fromUtf8(text_.constData() + runStart, pos_ - runStart));
    };
    while (pos_ < text_.size()) {
      const auto byte = static_cast<unsigned char>(text_[pos_]);
      if (byte == '"') {
        flushRun();
        ++pos_;
        return true;
      }
      if (byte < 0x20) {
        return refuse(
            pos_,
            QCoreApplication::translate("StrictJson", "a raw control character (byte 0x%1) in a %2")
                .arg(byte, 2, 16, QLatin1Char('0'))
                .arg(kindOfString(isKey)),
            isKey);
      }
      if (byte != '\\') {
        ++pos_;
        continue;
      }
      flushRun();
      const char escape = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
      if (escape == 'u') {
        const ushort unit = text_.mid(pos_ + 2, 4).toUShort(nullptr, 16);
        if (unit == 0) {
          return refuse(pos_,
                        QCoreApplication::translate("StrictJson",
                                                    "a NUL character (\\u0000) "
                                                    "in a %1")
                            .arg(kindOfString(isKey)),
                        isKey);
        }
        if (isKey) decoded->append(QChar(unit));
        pos_ += 6;
      } else {
        if (isKey) decoded->append(QLatin1Char(unescaped(escape)));
        pos_ += 2;
      }
      runStart = pos_;
    }
    return true;  // QJsonDocument accepted the text, so a string always ends
  }

  static char unescaped(char escape) {
    switch (escape) {
      case 'b':
        return '\b';
      case 'f':
        return '\f';
      case 'n':
        return '\n';
      case 'r':
        return '\r';
      case 't':
        return '\t';
      default:
        return escape;  // '"', '\\', '/'
    }
  }

  static QString kindOfString(bool isKey) {
    return isKey ? QCoreApplication::translate("StrictJson", "key")
                 : QCoreApplication::translate("StrictJson", "string");
  }

  /// The JSON path of the current value (or, with `keyOnly`, of the object holding the key
  /// being read): `walls[2].texture.kind`.
  QString path(bool keyOnly) const {
    QString p;
    const size_t end = keyOnly ? stack_.size() - 1 : stack_.size();
    for (size_t i = 0; i < end; ++i) {
      const Container& c = stack_[i];
      if (c.object) {
        if (!p.isEmpty()) p += QLatin1Char('.');
        p += c.key;
      } else {
        p += QStringLiteral("[%1]").arg(c.index);
      }
    }
    return p;
  }

  std::pair<qsizetype, qsizetype> lineAndColumn(qsizetype offset) const {
    const QByteArray before = text_.left(offset);
    return {before.count('\n') + 1, offset - (before.lastIndexOf('\n') + 1) + 1};
  }

  /// Fills *error_ for a refusal at `offset`; always false. A key's own path is its object's path
  /// and the key (the key's text is in the problem when it matters).
  bool refuse(qsizetype offset, const QString& problem, bool inKey = false,
              const QString& more = QString()) {
    if (!error_) return false;
    const auto [line, column] = lineAndColumn(offset);
    error_->kind = StrictJsonError::Kind::Refused;
    error_->offset = offset;
    error_->line = line;
    error_->column = column;
    error_->path = elide(path(inKey));
    error_->problem = QCoreApplication::translate("StrictJson", "%1 at line %2, column %3")
                          .arg(problem)
                          .arg(line)
                          .arg(column) +
                      more;
    return false;
  }

  const QByteArray& text_;
  qsizetype pos_ = 0;
  std::vector<Container> stack_;
  StrictJsonError* error_ = nullptr;
};

}  // namespace

QString StrictJsonError::located() const {
  return path.isEmpty() ? problem : QStringLiteral("%1: %2").arg(path, problem);
}

std::optional<QJsonObject> parseStrictJsonObject(const QByteArray& text, StrictJsonError* error) {
  QJsonParseError parseError;
  const QJsonDocument document = QJsonDocument::fromJson(text, &parseError);
  StrictJsonError local;
  StrictJsonError& e = error ? *error : local;
  if (parseError.error != QJsonParseError::NoError) {
    e.kind = StrictJsonError::Kind::Syntax;
    e.offset = std::min<qsizetype>(parseError.offset, text.size());
    const QByteArray before = text.left(e.offset);
    e.line = before.count('\n') + 1;
    e.column = before.size() - (before.lastIndexOf('\n') + 1) + 1;
    e.path.clear();
    e.problem = parseError.errorString();
    return std::nullopt;
  }
  if (!document.isObject()) {
    e = StrictJsonError{StrictJsonError::Kind::NotAnObject,
                        0,
                        1,
                        1,
                        QString(),
                        QCoreApplication::translate("StrictJson", "not a JSON object")};
    return std::nullopt;
  }
  if (!StrictScanner(text).scan(&e)) return std::nullopt;
  return document.object();
}

}  // namespace retrace
