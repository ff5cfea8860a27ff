#include "ui/controllers/DemoRouteBuilder.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QPointer>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QThread>

#include "core/route/RouteStorage.h"
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/WorldLoader.h"
#include "ui/Logging.h"

namespace retrace::ui {

DemoRouteBuilder::DemoRouteBuilder(QObject* parent) : QObject(parent) {}

DemoRouteBuilder::~DemoRouteBuilder() {
  if (thread_ && !thread_->wait(3000)) {
    // Teaching cannot be interrupted midway; leave the thread to the process's exit.
    qCWarning(lcUi) << "the demo route is still being taught; abandoned";
    thread_->setParent(nullptr);
    thread_ = nullptr;
  }
}

QString DemoRouteBuilder::cachedRoutePath(const QString& world) {
  QString name = world;
  name.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_-]+")), QStringLiteral("-"));
  const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return QDir(base).filePath(QStringLiteral("demo-routes/%1.retrace").arg(name));
}

bool DemoRouteBuilder::isBuilding() const { return thread_ && thread_->isRunning(); }

void DemoRouteBuilder::build(const QString& world, const QString& destination) {
  if (isBuilding()) return;
  QPointer<DemoRouteBuilder> self(this);
  thread_ = QThread::create([self, world, destination] {
    QString error;
    sim::WorldError worldError;
    const auto loaded = sim::loadWorld(world, &worldError);
    std::optional<route::Route> route;
    if (!loaded) {
      error = worldError.message();
    } else {
      sim::MvhTeachSettings settings;
      settings.progress = [self](int done, int total) {
        if (!self) return;
        QMetaObject::invokeMethod(
            self.data(),
            [self, done, total] {
              if (self) emit self->progress(done, total);
            },
            Qt::QueuedConnection);
      };
      route =
          sim::runMvhTeach(*loaded, settings, QFileInfo(destination).completeBaseName(), &error);
    }
    if (route) {
      QDir().mkpath(QFileInfo(destination).absolutePath());
      const route::SaveResult saved = route::RouteStorage::save(*route, destination);
      if (!saved.ok()) {
        error = saved.error->toString();
        route.reset();
      }
    }
    if (!self) return;
    const bool ok = route.has_value();
    QMetaObject::invokeMethod(
        self.data(),
        [self, ok, error, destination] {
          if (!self) return;
          if (ok) {
            emit self->finished(destination);
          } else {
            emit self->failed(error);
          }
        },
        Qt::QueuedConnection);
  });
  thread_->setParent(this);
  thread_->start(QThread::LowPriority);
}

}  // namespace retrace::ui
