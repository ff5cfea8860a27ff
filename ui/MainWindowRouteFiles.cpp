// The main window's route files: opening (with a dialog for a route that does not open), saving,
// the route a teaching run saves, and the recovery of an interrupted teaching.
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

#include "ui/MainWindow.h"
#include "ui/RefusalBox.h"
#include "ui/controllers/TeachController.h"
#include "ui/route/RouteDocument.h"
#include "ui/route/RoutePrompts.h"

namespace retrace::ui {

bool MainWindow::openRouteOrRefuse(const QString& path) {
  if (!settleUnsavedChanges(this, *document_)) return false;  // the operator cancelled
  QString why;
  if (document_->load(path, &why)) return true;  // onRouteOpened() did the rest
  showRefusal(this, tr("Cannot open the route"),
              tr("The route %1 cannot be opened:\n%2").arg(QDir::toNativeSeparators(path), why));
  return false;
}

void MainWindow::finishTeaching() {
  const QString folder = dataFolder(QStringLiteral("routes"));
  QDir().mkpath(folder);
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save the taught route"), QDir(folder).filePath(QStringLiteral("route.retrace")),
      tr("Routes (*.retrace)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".retrace"))) path += QStringLiteral(".retrace");
  teach_->finish(path);
}

void MainWindow::offerRecovery() {
  if (!teach_->hasRecoverableRoute()) return;
  const auto answer = QMessageBox::question(
      this, tr("Recover the route?"),
      tr("Teaching a route was interrupted. Recover the waypoints taught so far?"),
      QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
  if (answer != QMessageBox::Yes) {
    teach_->dropRecoverableRoute();
    return;
  }
  const QString folder = dataFolder(QStringLiteral("routes"));
  QDir().mkpath(folder);
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save the recovered route"),
      QDir(folder).filePath(QStringLiteral("recovered.retrace")), tr("Routes (*.retrace)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".retrace"))) path += QStringLiteral(".retrace");
  QString error;
  if (teach_->recoverRoute(path, &error)) {
    openRouteOrRefuse(path);
  } else {
    showRefusal(this, tr("Not recovered"),
                tr("The interrupted route was not saved to %1: %2").arg(path, error));
  }
}

void MainWindow::openDialog() {
  const QString path = QFileDialog::getExistingDirectory(
      this, tr("Open a route folder (NAME.retrace)"), QFileInfo(routePath()).absolutePath());
  if (!path.isEmpty()) openRouteOrRefuse(path);
}

void MainWindow::save() {
  QString error;
  if (!hasRoute()) return;
  if (document_->save(&error)) {
    showMessage(tr("Saved %1").arg(routePath()));
  } else {
    showRefusal(this, tr("Not saved"),
                tr("The route %1 was not saved: %2\nThe copy on disk is unchanged.")
                    .arg(routePath(), error));
  }
}

void MainWindow::saveAs() {
  if (!hasRoute()) return;
  QString path = QFileDialog::getSaveFileName(this, tr("Save the route as"), routePath(),
                                              tr("Routes (*.retrace)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".retrace"))) path += QStringLiteral(".retrace");
  QString error;
  if (document_->saveAs(path, &error)) {
    showMessage(tr("Saved %1").arg(routePath()));
  } else {
    showRefusal(this, tr("Not saved"), tr("The route was not saved as %1: %2").arg(path, error));
  }
}

}  // namespace retrace::ui
