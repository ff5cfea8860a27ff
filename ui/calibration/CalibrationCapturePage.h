#pragma once

#include <QWizardPage>

class QLabel;
class QPushButton;
class QTimer;

namespace retrace::ui {

class CalibrationWizard;
class CoverageMapView;

/// The wizard's first page: the live view with the board found in it, the coverage map, and the
/// button that captures a view. Complete with three views or more.
class CalibrationCapturePage : public QWizardPage {
  Q_OBJECT

 public:
  explicit CalibrationCapturePage(CalibrationWizard* wizard);

  void initializePage() override;
  bool isComplete() const override;
  QPushButton* captureButton() const { return capture_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void refresh();

  CalibrationWizard* wizard_;
  QLabel* live_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* capture_ = nullptr;
  CoverageMapView* coverage_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace retrace::ui
