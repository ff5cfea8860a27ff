#pragma once

#include <QString>

namespace retrace {

/// The longest user-given text (a key, a value, an argument) that a message echoes in full.
inline constexpr qsizetype kMaxEchoedChars = 80;

/// `text` as a message may quote it: at most kMaxEchoedChars characters, the rest replaced by
/// "… (N characters)" so that a 10 MB value does not end up in a terminal or a log; control
/// characters (a NUL, a newline) are shown as \uXXXX so that the message stays one line.
QString elide(const QString& text);

}  // namespace retrace
