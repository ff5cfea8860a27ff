#include "core/Elide.h"

#include <QCoreApplication>

namespace retrace {

QString elide(const QString& text) {
  QString shown;
  const qsizetype kept = std::min(text.size(), kMaxEchoedChars);
  shown.reserve(kept + 24);
  for (qsizetype i = 0; i < kept; ++i) {
    const QChar c = text[i];
    if (c.unicode() < 0x20 || c.unicode() == 0x7f) {
      shown += QStringLiteral("\\u%1").arg(c.unicode(), 4, 16, QLatin1Char('0'));
    } else {
      shown += c;
    }
  }
  // Do not cut a surrogate pair in half.
  if (kept < text.size() && !shown.isEmpty() && shown.back().isHighSurrogate()) shown.chop(1);
  if (kept == text.size()) return shown;
  return QCoreApplication::translate("Elide", "%1… (%2 characters)").arg(shown).arg(text.size());
}

}  // namespace retrace
