#pragma once

#include <QStringList>

namespace retrace {

/// True when `a` comes before `b` in natural order: runs of digits compare as numbers, so
/// "img2.png" comes before "img10.png"; independent of the locale.
bool naturalLess(const QString& a, const QString& b);

/// Sorts names in natural order.
void sortNaturally(QStringList& names);

}  // namespace retrace
