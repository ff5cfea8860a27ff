#include "ui/widgets/PastReplayDialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonDocument>
#include <QLabel>
#include <QMessageBox>
#include <QVBoxLayout>
#include <algorithm>

#include "core/InputFile.h"
#include "core/StrictJson.h"
#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "ui/widgets/ReplaySummary.h"
#include "ui/widgets/TelemetryPlots.h"

namespace retrace::ui {

PastReplayDialog::PastReplayDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("pastReplayDialog"));
  summary_ = new QLabel;
  summary_->setObjectName(QStringLiteral("pastReplaySummary"));
  summary_->setWordWrap(true);
  summary_->setTextFormat(Qt::RichText);
  plots_ = new TelemetryPlots;
  plots_->setObjectName(QStringLiteral("pastReplayPlots"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(plots_, 1);
  layout->addWidget(buttons);
  resize(1000, 760);
}

std::unique_ptr<PastReplayDialog> PastReplayDialog::open(const QString& folder, QWidget* parent,
                                                         QString* error) {
  const auto fail = [&](const QString& why) -> std::unique_ptr<PastReplayDialog> {
    if (error) *error = why;
    return nullptr;
  };
  const QDir dir(folder);
  const QString reportPath = dir.filePath(QStringLiteral("report.json"));
  QString problem;
  const auto bytes = readInputFile(reportPath, input_limits::kSmallJsonBytes, &problem);
  if (!bytes) return fail(tr("%1: cannot read it: %2").arg(reportPath, problem));
  StrictJsonError jsonError;
  const std::optional<QJsonObject> json = parseStrictJsonObject(*bytes, &jsonError);
  if (!json) {
    if (jsonError.kind == StrictJsonError::Kind::Syntax) {
      return fail(tr("%1: not valid JSON at line %2, column %3: %4")
                      .arg(reportPath)
                      .arg(jsonError.line)
                      .arg(jsonError.column)
                      .arg(jsonError.problem));
    }
    return fail(tr("%1: %2").arg(reportPath, jsonError.located()));
  }
  QString why;
  const auto report = homing::ReplayReport::fromJson(*json, &why);
  if (!report) return fail(tr("%1: %2").arg(reportPath, why));
  const QString csvPath = dir.filePath(QStringLiteral("telemetry.csv"));
  const auto rows = homing::readTelemetryCsv(csvPath, &why);
  if (!rows) return fail(why.contains(csvPath) ? why : tr("%1: %2").arg(csvPath, why));

  std::unique_ptr<PastReplayDialog> dialog(new PastReplayDialog(parent));
  dialog->setWindowTitle(tr("Replay of %1 (%2), %3")
                             .arg(report->route.isEmpty() ? folder : report->route, report->method,
                                  QDir(folder).dirName()));
  dialog->summary_->setText(replaySummaryHtml(*report));
  // The whole run in view, not the live replay's scrolling window.
  const double end_s = rows->empty() ? 1.0 : rows->back().record.t_s;
  dialog->plots_->setWindow(std::max(1.0, end_s + 1.0));
  // A run longer than the plots hold is thinned evenly; every arrival is kept.
  const std::size_t half = std::max<std::size_t>(1, dialog->plots_->capacity() / 2);
  const std::size_t stride = std::max<std::size_t>(1, (rows->size() + half - 1) / half);
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const homing::TelemetryRecord& record = (*rows)[i].record;
    if (i % stride == 0 || record.arrived) dialog->plots_->append(record);
  }
  dialog->plots_->refresh();
  return dialog;
}

void PastReplayDialog::chooseAndShow(QWidget* parent, const QString& routePath) {
  QString start = QDir::homePath();
  if (!routePath.isEmpty()) {
    const QFileInfo route(routePath);
    QString base = route.fileName();
    if (base.endsWith(QLatin1String(".retrace"))) base.chop(8);
    const QString replays = QDir(route.absolutePath()).filePath(base + QStringLiteral(".replays"));
    start = QDir(replays).exists() ? replays : route.absolutePath();
  }
  const QString folder = QFileDialog::getExistingDirectory(
      parent, tr("Open a past replay (the folder with report.json and telemetry.csv)"), start);
  if (folder.isEmpty()) return;
  QString error;
  auto dialog = open(folder, parent, &error);
  if (!dialog) {
    QMessageBox::warning(parent, tr("Cannot open the replay"), error);
    return;
  }
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog.release()->show();
}

QString PastReplayDialog::summaryText() const { return summary_->text(); }

}  // namespace retrace::ui
