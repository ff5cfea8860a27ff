#include "core/vision/Features.h"

namespace retrace::vision {

QString featureTypeName(FeatureType type) {
  switch (type) {
    case FeatureType::Sift:
      return QStringLiteral("sift");
    case FeatureType::Orb:
      return QStringLiteral("orb");
    case FeatureType::Akaze:
      return QStringLiteral("akaze");
  }
  return QStringLiteral("sift");
}

std::optional<FeatureType> parseFeatureType(const QString& name) {
  const QString n = name.trimmed().toLower();
  if (n == QLatin1String("sift")) return FeatureType::Sift;
  if (n == QLatin1String("orb")) return FeatureType::Orb;
  if (n == QLatin1String("akaze")) return FeatureType::Akaze;
  return std::nullopt;
}

}  // namespace retrace::vision
