#include "ui/route/RouteModeWidget.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSplitter>
#include <QVBoxLayout>
#include <opencv2/imgproc.hpp>

#include "core/vision/FeatureExtractor.h"
#include "ui/ImageConversion.h"
#include "ui/widgets/ImageView.h"

namespace retrace::ui {

namespace {
/// The image with its keypoints drawn as small circles (the route's feature type).
QImage withFeatures(const cv::Mat& image, vision::FeatureType type) {
  vision::FeatureExtractorParams params;
  params.type = type;
  vision::FeatureExtractor extractor(params);
  const vision::FeatureSet features = extractor.extract(image);
  cv::Mat colour;
  if (image.channels() == 1) {
    cv::cvtColor(image, colour, cv::COLOR_GRAY2BGR);
  } else {
    colour = image.clone();
  }
  for (const cv::KeyPoint& k : features.keypoints) {
    cv::circle(colour, k.pt, std::max(2, int(k.size / 4)), cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
  }
  return matToQImage(colour);
}
}  // namespace

RouteModeWidget::RouteModeWidget(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("routeMode"));
  header_ = new QLabel(tr("No route open. Teach one, or open one with File > Open."));
  header_->setObjectName(QStringLiteral("routeHeader"));
  list_ = new QListWidget;
  list_->setObjectName(QStringLiteral("waypointList"));
  list_->setIconSize(QSize(96, 72));
  image_ = new ImageView(tr("Select a waypoint to see its image and features."));
  image_->setObjectName(QStringLiteral("waypointImage"));
  details_ = new QLabel;
  details_->setObjectName(QStringLiteral("waypointDetails"));
  details_->setWordWrap(true);
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->addWidget(image_, 1);
  rightLayout->addWidget(details_);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(list_);
  split->addWidget(right);
  split->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(header_);
  layout->addWidget(split, 1);
  connect(list_, &QListWidget::currentRowChanged, this, &RouteModeWidget::showWaypoint);
}

void RouteModeWidget::setRoute(const QString& path, const route::Route& route) {
  route_ = route;
  header_->setText(tr("%1: %2 waypoints (%3 stop), %4 m taught, %5")
                       .arg(route.name.isEmpty() ? QFileInfo(path).fileName() : route.name)
                       .arg(route.waypoints.size())
                       .arg(route.count(route::WaypointKind::Stop))
                       .arg(route.taughtLength_m(), 0, 'f', 1)
                       .arg(path));
  list_->clear();
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    const route::Waypoint& w = route.waypoints[i];
    const QImage thumb =
        matToQImage(w.image).scaled(96, 72, Qt::KeepAspectRatio, Qt::SmoothTransformation);
    list_->addItem(new QListWidgetItem(QIcon(QPixmap::fromImage(thumb)),
                                       tr("%1  %2\nx %3 m, z %4 m, %5°")
                                           .arg(i + 1)
                                           .arg(route::waypointKindName(w.kind))
                                           .arg(w.odometry.x_m, 0, 'f', 2)
                                           .arg(w.odometry.z_m, 0, 'f', 2)
                                           .arg(w.odometry.heading_deg, 0, 'f', 0)));
  }
  if (!route.waypoints.empty()) list_->setCurrentRow(0);
}

int RouteModeWidget::selectedWaypoint() const { return list_->currentRow(); }
void RouteModeWidget::selectWaypoint(int index) { list_->setCurrentRow(index); }

void RouteModeWidget::showWaypoint(int index) {
  if (index < 0 || index >= int(route_.waypoints.size())) {
    image_->setImage({});
    details_->clear();
    return;
  }
  const route::Waypoint& w = route_.waypoints[index];
  image_->setImage(withFeatures(w.image, route_.features));
  QString text = tr("Waypoint %1 (%2), taught at %3 s; odometry x %4 m, z %5 m, heading %6°.")
                     .arg(index + 1)
                     .arg(route::waypointKindName(w.kind))
                     .arg(w.t_s, 0, 'f', 1)
                     .arg(w.odometry.x_m, 0, 'f', 2)
                     .arg(w.odometry.z_m, 0, 'f', 2)
                     .arg(w.odometry.heading_deg, 0, 'f', 1);
  if (!w.notes.isEmpty()) text += QLatin1Char(' ') + tr("Notes: %1").arg(w.notes);
  details_->setText(text);
}

}  // namespace retrace::ui
