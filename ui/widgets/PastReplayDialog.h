#pragma once

#include <QDialog>
#include <memory>

class QLabel;

namespace retrace::ui {

class TelemetryPlots;

/// A past replay opened again from the folder it saved (report.json and telemetry.csv beside
/// the route, in ROUTE.replays/DATE): its summary and its plots over the whole run.
class PastReplayDialog : public QDialog {
  Q_OBJECT

 public:
  /// Reads the folder; null with *error naming the file and the problem when it cannot.
  static std::unique_ptr<PastReplayDialog> open(const QString& folder, QWidget* parent,
                                                QString* error);

  /// Asks for a replay folder (starting in the route's ROUTE.replays folder when there is one)
  /// and shows it; a folder that cannot be read is explained in a message box.
  static void chooseAndShow(QWidget* parent, const QString& routePath);

  TelemetryPlots* plots() const { return plots_; }
  QString summaryText() const;

 private:
  explicit PastReplayDialog(QWidget* parent);

  TelemetryPlots* plots_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace retrace::ui
