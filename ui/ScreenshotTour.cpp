#include "ui/ScreenshotTour.h"

#include <QDir>
#include <QElapsedTimer>
#include <QPixmap>
#include <QTimer>
#include <memory>

#include "ui/MainWindow.h"
#include "ui/controllers/ReplayController.h"
#include "ui/controllers/TeachController.h"
#include "ui/route/RouteModeWidget.h"
#include "ui/widgets/ImageView.h"
#include "ui/widgets/ReplayModeWidget.h"
#include "ui/widgets/SimMapView.h"
#include "ui/widgets/TelemetryPlots.h"

namespace retrace::ui {

namespace {
constexpr int kReplaySamples = 120;  // 12 s of simulated replay in the plots
}

ScreenshotTour::ScreenshotTour(MainWindow* window, QString folder, QObject* parent)
    : QObject(parent), window_(window), folder_(std::move(folder)) {}

void ScreenshotTour::start() {
  if (!QDir().mkpath(folder_)) {
    emit done(false, tr("cannot create the folder %1").arg(folder_));
    return;
  }
  waitFor([this] { return window_->hasRoute(); }, 900000, tr("a route to replay"),
          [this] { teach(); });
}

void ScreenshotTour::waitFor(std::function<bool()> condition, int timeout_ms, const QString& what,
                             std::function<void()> then) {
  auto* timer = new QTimer(this);
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  connect(timer, &QTimer::timeout, this, [=, this] {
    if (condition()) {
      timer->deleteLater();
      timer->stop();
      then();
    } else if (clock->elapsed() > timeout_ms) {
      timer->deleteLater();
      timer->stop();
      emit done(false, tr("gave up waiting for %1").arg(what));
    }
  });
  timer->start(100);
}

bool ScreenshotTour::save(QWidget* widget, const QString& name) {
  const QString path = QDir(folder_).filePath(name);
  if (!widget->grab().save(path, "PNG")) return false;
  written_ << path;
  return true;
}

void ScreenshotTour::teach() {
  window_->setMode(MainWindow::Mode::Teach);
  TeachController* teach = window_->teachController();
  auto* live = window_->findChild<ImageView*>(QStringLiteral("teachCamera"));
  waitFor([live] { return live && !live->image().isNull(); }, 120000, tr("the live camera"),
          [this, teach] {
            teach->startTeaching(QStringLiteral("screenshot"));
            teach->setDrive(0.2, 0.0);
            QTimer::singleShot(1500, this, [teach] { teach->markWaypoint(); });
            waitFor([teach] { return teach->waypointCount() >= 1; }, 120000,
                    tr("a captured reference"),
                    [this, teach] {
                      teach->setDrive(0.15, 4.0);
                      QTimer::singleShot(1500, this, [this, teach] {
                        teach->setDrive(0.0, 0.0);
                        if (!save(window_, QStringLiteral("teach.png"))) {
                          emit done(false, tr("cannot save teach.png"));
                          return;
                        }
                        teach->discard();
                        waitFor([teach] { return !teach->isTeaching(); }, 30000,
                                tr("the end of teaching"), [this] { route(); });
                      });
                    });
          });
}

void ScreenshotTour::route() {
  window_->setMode(MainWindow::Mode::Route);
  QTimer::singleShot(300, this, [this] {
    window_->routeMode()->waitForChecks();  // the warnings panel filled
    if (!save(window_, QStringLiteral("route.png"))) {
      emit done(false, tr("cannot save route.png"));
      return;
    }
    replay();
  });
}

void ScreenshotTour::replay() {
  window_->setSimulationRate(0.0);  // as fast as the host can: the plots fill quickly
  window_->setMode(MainWindow::Mode::Replay);
  ReplayModeWidget* mode = window_->replayMode();
  auto finished = std::make_shared<bool>(false);
  connect(mode, &ReplayModeWidget::replayFinished, this, [finished] { *finished = true; });
  mode->startReplay();
  waitFor([mode, finished] { return *finished || mode->plots()->sampleCount() >= kReplaySamples; },
          600000, tr("replay telemetry"),
          [this, mode] {
            mode->plots()->refresh();
            QTimer::singleShot(200, this, [this, mode] {
              const bool ok = save(window_, QStringLiteral("replay.png")) &&
                              save(mode->map(), QStringLiteral("map.png"));
              window_->replayController()->stop();
              emit done(ok, ok ? tr("wrote %1").arg(written_.join(QStringLiteral(", ")))
                               : tr("cannot save the replay screenshots"));
            });
          });
}

}  // namespace retrace::ui
