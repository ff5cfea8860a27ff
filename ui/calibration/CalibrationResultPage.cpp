#include "ui/calibration/CalibrationResultPage.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/calibration/CalibrationWizard.h"

namespace retrace::ui {

CalibrationResultPage::CalibrationResultPage(CalibrationWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Calibration result"));
  setSubTitle(
      tr("Good: below 0.5 px RMS, over many views that cover the image at different tilts."));
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("summary"));
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("verdict"));
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  views_ = new QTreeWidget(this);
  views_->setObjectName(QStringLiteral("views"));
  views_->setHeaderLabels({tr("View"), tr("Error (px)"), tr("")});
  views_->setRootIsDecorated(false);
  views_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  path_ = new QLineEdit(this);
  path_->setObjectName(QStringLiteral("path"));
  save_ = new QPushButton(tr("&Save and attach to the camera"), this);
  save_->setObjectName(QStringLiteral("save"));
  saved_ = new QLabel(this);
  saved_->setObjectName(QStringLiteral("saved"));
  saved_->setWordWrap(true);

  auto* file = new QHBoxLayout;
  file->addWidget(new QLabel(tr("Calibration file:"), this));
  file->addWidget(path_, 1);
  file->addWidget(save_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(verdict_);
  layout->addWidget(views_, 1);
  layout->addLayout(file);
  layout->addWidget(saved_);

  connect(path_, &QLineEdit::textEdited, wizard_, &CalibrationWizard::setCalibrationPath);
  connect(save_, &QPushButton::clicked, this, [this] { save(); });
}

void CalibrationResultPage::initializePage() {
  isSaved_ = false;
  saved_->clear();
  views_->clear();
  path_->setText(wizard_->calibrationPath());
  verdict_->clear();
  QString error;
  if (!wizard_->calibrate(&error)) {
    summary_->setText(tr("The calibration failed: %1").arg(error));
    save_->setEnabled(false);
    emit completeChanged();
    return;
  }
  const calibration::CalibrationResult& r = *wizard_->result();
  const CameraModel& c = r.calibration.camera;
  summary_->setText(tr("RMS reprojection error %1 px over %2 views (%3×%4)\n"
                       "fx %5 px, fy %6 px, cx %7 px, cy %8 px")
                        .arg(r.rms_px, 0, 'f', 3)
                        .arg(r.usedViews)
                        .arg(c.width)
                        .arg(c.height)
                        .arg(c.fx_px, 0, 'f', 1)
                        .arg(c.fy_px, 0, 'f', 1)
                        .arg(c.cx_px, 0, 'f', 1)
                        .arg(c.cy_px, 0, 'f', 1));
  showVerdict(r);
  for (const calibration::CalibrationView& v : r.views) {
    if (!v.boardFound) continue;
    auto* item = new QTreeWidgetItem(views_);
    item->setText(0, v.name);
    item->setText(1, QString::number(v.error_px, 'f', 3));
    item->setText(2, v.bad ? tr("bad view") : QString());
  }
  save_->setEnabled(true);
  emit completeChanged();
}

void CalibrationResultPage::showVerdict(const calibration::CalibrationResult& r) {
  const calibration::CalibrationQuality& q = r.quality;
  const QStringList warnings = calibration::calibrationWarnings(q);
  const QString facts =
      tr("%n view(s), covering %1% of the image, the board's tilt differing by up to %2°.", nullptr,
         q.views)
          .arg(qRound(100.0 * q.coveredFraction))
          .arg(q.tiltSpread_deg, 0, 'f', 0);
  const auto bad = std::count_if(r.views.begin(), r.views.end(),
                                 [](const calibration::CalibrationView& v) { return v.bad; });
  if (warnings.isEmpty() && r.rms_px < 0.5) {
    QString text = tr("<b>Good:</b> %1").arg(facts.toHtmlEscaped());
    if (bad > 0) {
      text += QLatin1Char(' ') +
              tr("%n view(s) flagged bad below: capturing them again may lower the error.", nullptr,
                 int(bad))
                  .toHtmlEscaped();
    }
    verdict_->setText(text);
    verdict_->setStyleSheet(QStringLiteral("QLabel { color: #1b5e20; }"));
    return;
  }
  QString html = tr("<b>Do not trust this calibration yet:</b> %1").arg(facts.toHtmlEscaped());
  html += QStringLiteral("<ul>");
  for (const QString& w : warnings) html += QStringLiteral("<li>%1</li>").arg(w.toHtmlEscaped());
  if (r.rms_px >= 0.5) {
    html += QStringLiteral("<li>%1</li>")
                .arg(tr("The RMS reprojection error is %1 px (below 0.5 px is good): drop the "
                        "bad views or capture sharper ones.")
                         .arg(r.rms_px, 0, 'f', 2)
                         .toHtmlEscaped());
  }
  html += QStringLiteral("</ul>") + tr("Go back and capture more views.");
  verdict_->setText(html);
  verdict_->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; }"));
}

bool CalibrationResultPage::isComplete() const { return isSaved_; }

void CalibrationResultPage::save() {
  wizard_->setCalibrationPath(path_->text());
  QString error;
  isSaved_ = wizard_->saveCalibration(&error);
  saved_->setText(isSaved_ ? tr("Saved. The camera is now %1").arg(wizard_->attachedCameraUri())
                           : tr("Not saved: %1").arg(error));
  emit completeChanged();
}

}  // namespace retrace::ui
