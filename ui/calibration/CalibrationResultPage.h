#pragma once

#include <QWizardPage>

class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace retrace::calibration {
struct CalibrationResult;
}

namespace retrace::ui {

class CalibrationWizard;

/// The wizard's last page: calibrates on the captured views and shows the RMS reprojection error,
/// the intrinsics and every view's error (bad views flagged); saves the YAML and attaches it to
/// the camera. Complete once saved. Below the figures, the verdict: whether the views are enough
/// to trust them (core/calibration's CalibrationQuality: too few views, too little of the image
/// covered, views too alike), with what to do when they are not.
class CalibrationResultPage : public QWizardPage {
  Q_OBJECT

 public:
  explicit CalibrationResultPage(CalibrationWizard* wizard);

  void initializePage() override;
  bool isComplete() const override;
  QPushButton* saveButton() const { return save_; }
  QLabel* summary() const { return summary_; }
  QLabel* verdict() const { return verdict_; }

 private:
  void save();
  void showVerdict(const calibration::CalibrationResult& result);

  CalibrationWizard* wizard_;
  QLabel* summary_ = nullptr;
  QLabel* verdict_ = nullptr;
  QTreeWidget* views_ = nullptr;
  QLineEdit* path_ = nullptr;
  QPushButton* save_ = nullptr;
  QLabel* saved_ = nullptr;
  bool isSaved_ = false;
};

}  // namespace retrace::ui
