#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

class QWidget;

namespace retrace::ui {

class MainWindow;

/// Visits each mode of the main window and saves it as PNG (teach.png while driving, route.png,
/// replay.png mid-run with the plots filled, map.png), for `retrace gui --screenshot DIR` and
/// the documentation. Then emits done().
class ScreenshotTour : public QObject {
  Q_OBJECT

 public:
  ScreenshotTour(MainWindow* window, QString folder, QObject* parent = nullptr);
  void start();
  const QStringList& written() const { return written_; }

 signals:
  void done(bool ok, const QString& message);

 private:
  void waitFor(std::function<bool()> condition, int timeout_ms, const QString& what,
               std::function<void()> then);
  bool save(QWidget* widget, const QString& name);
  void teach();
  void route();
  void replay();

  MainWindow* window_;
  QString folder_;
  QStringList written_;
};

}  // namespace retrace::ui
