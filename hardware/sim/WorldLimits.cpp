#include "hardware/sim/WorldLimits.h"

#include <QCoreApplication>

namespace retrace::sim::detail {

std::vector<JsonField> elementsUpTo(const JsonField& list, int limit) {
  std::vector<JsonField> elements = list.elements();
  if (elements.size() > std::size_t(limit)) {
    list.fail(QCoreApplication::translate(
                  "WorldLoader",
                  "%1 elements, more than a world may have (at most %2; see \"Limits\" in "
                  "docs/world-format.md)")
                  .arg(elements.size())
                  .arg(limit));
  }
  return elements;
}

}  // namespace retrace::sim::detail
