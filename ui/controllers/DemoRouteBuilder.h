#pragma once

#include <QObject>
#include <QString>

class QThread;

namespace retrace::ui {

/// Teaches a built-in world's route with the scripted operator on a worker thread, so that the
/// demo has a route to replay at once. The route is cached (cachedRoutePath()) and taught only
/// when the cache is missing.
class DemoRouteBuilder : public QObject {
  Q_OBJECT

 public:
  explicit DemoRouteBuilder(QObject* parent = nullptr);
  ~DemoRouteBuilder() override;

  /// Where the demo route of `world` is cached: under the application's data folder.
  static QString cachedRoutePath(const QString& world);
  /// Starts teaching `world`'s route into `destination`; finished() or failed() follow.
  void build(const QString& world, const QString& destination);
  bool isBuilding() const;

 signals:
  /// The scripted operator has driven `done` of the route's `total` waypoints.
  void progress(int done, int total);
  void finished(const QString& destination);
  void failed(const QString& message);

 private:
  QThread* thread_ = nullptr;
};

}  // namespace retrace::ui
