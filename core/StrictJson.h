#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <optional>

namespace retrace {

/// The deepest nesting of objects and arrays a Retrace JSON file may have (routes and worlds need
/// 4 levels).
inline constexpr int kMaxJsonDepth = 64;

/// Why a JSON text was refused by parseStrictJsonObject().
struct StrictJsonError {
  enum class Kind {
    Syntax,       ///< not JSON: Qt's parser refused it (`problem` is its reason)
    NotAnObject,  ///< JSON, but the top level is not an object
    Refused,      ///< JSON that Retrace refuses: a duplicate key, a control character, too deep
  };
  Kind kind = Kind::Syntax;
  qsizetype offset = 0;  ///< byte offset of the problem in the text
  qsizetype line = 1;    ///< 1-based line of `offset`
  qsizetype column = 1;  ///< 1-based column (in bytes) of `offset`
  /// The JSON path of the offending key or value, e.g. `waypoints[3].image`; empty at the top.
  QString path;
  /// What is wrong, translated, one line; for Refused it ends with "at line L, column C".
  QString problem;

  /// "PATH: PROBLEM", or the problem alone at the top level.
  QString located() const;
};

/// Parses `text` as one JSON object, more strictly than QJsonDocument::fromJson (which it uses):
/// refuses a key that appears twice in one object (QJsonDocument keeps the last one silently, so
/// `"image": "../../etc/passwd", "image": "images/0000.png"` would be read as the second), a raw
/// control character (U+0000 … U+001F, which RFC 8259 forbids) or an escaped NUL (\u0000) in a
/// string, and nesting deeper than kMaxJsonDepth. Nothing with *error on refusal.
std::optional<QJsonObject> parseStrictJsonObject(const QByteArray& text, StrictJsonError* error);

}  // namespace retrace
