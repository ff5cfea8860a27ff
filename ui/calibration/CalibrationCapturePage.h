#pragma once

#include <QWizardPage>

class QLabel;
class QPushButton;
class QTimer;

namespace retrace::ui {

class CalibrationWizard;
class CoverageMapView;

/// The wizard's first page: the live view with the board found in it, the coverage map, and the
/// button that captures a view; for a recording also Next image and Capture all, which step
/// through it. Complete with three views or more.
class CalibrationCapturePage : public QWizardPage {
  Q_OBJECT

 public:
  explicit CalibrationCapturePage(CalibrationWizard* wizard);

  void initializePage() override;
  bool isComplete() const override;
  QPushButton* captureButton() const { return capture_; }
  QPushButton* nextImageButton() const { return next_; }
  QPushButton* captureAllButton() const { return captureAll_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void refresh();

  CalibrationWizard* wizard_;
  QLabel* live_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* capture_ = nullptr;
  QPushButton* next_ = nullptr;
  QPushButton* captureAll_ = nullptr;
  CoverageMapView* coverage_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace retrace::ui
