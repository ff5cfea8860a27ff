#include "ui/calibration/CalibrationCapturePage.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "ui/calibration/CalibrationWizard.h"
#include "ui/calibration/CoverageMapView.h"

namespace retrace::ui {

CalibrationCapturePage::CalibrationCapturePage(CalibrationWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Capture views of the board"));
  setSubTitle(
      tr("Show the whole chessboard at different places, distances and tilts; capture a "
         "view whenever its corners are drawn. Fill the coverage map."));
  live_ = new QLabel(this);
  live_->setObjectName(QStringLiteral("liveView"));
  live_->setMinimumSize(320, 240);
  live_->setAlignment(Qt::AlignCenter);
  live_->setText(tr("Waiting for the camera…"));
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("status"));
  status_->setWordWrap(true);
  capture_ = new QPushButton(tr("&Capture view"), this);
  capture_->setObjectName(QStringLiteral("capture"));
  capture_->setEnabled(false);
  next_ = new QPushButton(tr("Next &image"), this);
  next_->setObjectName(QStringLiteral("nextImage"));
  next_->setToolTip(tr("Skip this frame of the recording"));
  captureAll_ = new QPushButton(tr("Capture &all images"), this);
  captureAll_->setObjectName(QStringLiteral("captureAll"));
  captureAll_->setToolTip(tr("Capture this and every remaining frame that shows the board"));
  const bool recording = wizard_->stepsThroughRecording();
  next_->setVisible(recording);
  captureAll_->setVisible(recording);
  coverage_ = new CoverageMapView(&wizard_->coverage(), this);
  coverage_->setObjectName(QStringLiteral("coverageMap"));

  auto* side = new QVBoxLayout;
  side->addWidget(new QLabel(tr("Coverage"), this));
  side->addWidget(coverage_);
  side->addStretch();
  side->addWidget(capture_);
  side->addWidget(next_);
  side->addWidget(captureAll_);
  auto* top = new QHBoxLayout;
  top->addWidget(live_, 1);
  top->addLayout(side);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top, 1);
  layout->addWidget(status_);

  timer_ = new QTimer(this);
  connect(timer_, &QTimer::timeout, wizard_, [this] { wizard_->pollCamera(); });
  connect(capture_, &QPushButton::clicked, wizard_, [this] {
    wizard_->captureView();
    emit completeChanged();
  });
  connect(next_, &QPushButton::clicked, wizard_, [this] { wizard_->pollCamera(); });
  connect(captureAll_, &QPushButton::clicked, wizard_, [this] {
    wizard_->captureAllRemaining();
    emit completeChanged();
  });
  connect(wizard_, &CalibrationWizard::liveChanged, this, [this] { refresh(); });
  // The live view runs only while this page is shown; a recording shows its first frame and
  // then moves only when asked.
  connect(wizard_, &QWizard::currentIdChanged, this, [this] {
    if (wizard_->currentPage() == this && wizard_->stepsThroughRecording()) {
      if (!wizard_->liveFrameSeq()) wizard_->pollCamera();
      timer_->stop();
    } else if (wizard_->currentPage() == this && wizard_->liveInterval_ms() > 0) {
      timer_->start(wizard_->liveInterval_ms());
    } else {
      timer_->stop();
    }
  });
}

void CalibrationCapturePage::initializePage() { refresh(); }

void CalibrationCapturePage::resizeEvent(QResizeEvent* event) {
  QWizardPage::resizeEvent(event);
  refresh();  // the live view follows the page's size
}

bool CalibrationCapturePage::isComplete() const { return wizard_->capturedViews() >= 3; }

void CalibrationCapturePage::refresh() {
  // The coverage map refers to the wizard's coverage, which a new image size replaces.
  coverage_->setCoverage(&wizard_->coverage());
  const QImage image = wizard_->liveImage();
  if (!image.isNull()) {
    live_->setPixmap(QPixmap::fromImage(image).scaled(live_->size(), Qt::KeepAspectRatio,
                                                      Qt::SmoothTransformation));
  }
  status_->setText(wizard_->status());
  capture_->setEnabled(wizard_->canCapture());
  next_->setEnabled(!wizard_->recordingEnded());
  captureAll_->setEnabled(!wizard_->recordingEnded());
}

}  // namespace retrace::ui
