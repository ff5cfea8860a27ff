#include "ui/route/RouteModeWidget.h"

#include <QAction>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSplitter>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <opencv2/imgproc.hpp>

#include "core/CameraMountText.h"
#include "ui/ImageConversion.h"
#include "ui/Logging.h"
#include "ui/route/RetakeSource.h"
#include "ui/route/RouteCheckRunner.h"
#include "ui/route/RouteDocument.h"
#include "ui/route/WaypointList.h"
#include "ui/widgets/ImageView.h"

namespace retrace::ui {

namespace {
constexpr route::WaypointKind kKinds[3] = {route::WaypointKind::Intermediate,
                                           route::WaypointKind::Stop, route::WaypointKind::Final};

/// The image with its keypoints drawn as small circles.
QImage withFeatures(const cv::Mat& image, const vision::FeatureSet& features) {
  cv::Mat colour;
  if (image.channels() == 1) {
    cv::cvtColor(image, colour, cv::COLOR_GRAY2BGR);
  } else {
    colour = image.clone();
  }
  for (const cv::KeyPoint& k : features.keypoints) {
    cv::circle(colour, k.pt, std::max(2, int(k.size / 4)), cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
  }
  return matToQImage(colour);
}
}  // namespace

RouteModeWidget::~RouteModeWidget() {
  // Only the children: the document may be gone already (the main window owns it).
  for (QObject* child : findChildren<QObject*>()) child->disconnect(this);
}

RouteModeWidget::RouteModeWidget(QWidget* parent)
    : QWidget(parent), checks_(new RouteCheckRunner(this)) {
  setObjectName(QStringLiteral("routeMode"));
  name_ = new QLineEdit;
  name_->setObjectName(QStringLiteral("routeName"));
  name_->setPlaceholderText(tr("Route name"));
  name_->setEnabled(false);
  name_->setMinimumWidth(260);
  name_->setFocusPolicy(Qt::ClickFocus);  // the list has the keyboard when the mode opens
  header_ = new QLabel(tr("No route open. Teach one, or open one with File > Open."));
  header_->setObjectName(QStringLiteral("routeHeader"));
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Route:")));
  top->addWidget(name_);
  top->addWidget(header_, 1);

  list_ = new WaypointList;
  insert_ = addEditAction(tr("Insert (retake here)"), QStringLiteral("routeInsert"));
  delete_ = addEditAction(tr("Delete"), QStringLiteral("routeDelete"));
  delete_->setShortcut(QKeySequence::Delete);
  delete_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  up_ = addEditAction(tr("Move up"), QStringLiteral("routeMoveUp"));
  up_->setShortcut(QKeySequence(tr("Ctrl+Up")));
  down_ = addEditAction(tr("Move down"), QStringLiteral("routeMoveDown"));
  down_->setShortcut(QKeySequence(tr("Ctrl+Down")));
  for (QAction* a : {up_, down_}) a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  auto* separator = new QAction(this);
  separator->setSeparator(true);
  list_->addAction(separator);
  for (int i = 0; i < 3; ++i) {
    kindActions_[i] = new QAction(tr("Make %1").arg(waypointKindLabel(kKinds[i])), this);
    kindActions_[i]->setObjectName(QStringLiteral("routeMake") +
                                   route::waypointKindName(kKinds[i]));
    list_->addAction(kindActions_[i]);
    const route::WaypointKind kind = kKinds[i];
    connect(kindActions_[i], &QAction::triggered, this, [this, kind] { setSelectedKind(kind); });
  }
  list_->setContextMenuPolicy(Qt::ActionsContextMenu);
  connect(insert_, &QAction::triggered, this, &RouteModeWidget::insertRetake);
  connect(delete_, &QAction::triggered, this, &RouteModeWidget::deleteSelected);
  connect(up_, &QAction::triggered, this, [this] { moveSelected(-1); });
  connect(down_, &QAction::triggered, this, [this] { moveSelected(+1); });

  auto* buttons = new QHBoxLayout;
  for (QAction* a : {insert_, delete_, up_, down_}) {
    auto* button = new QToolButton;
    button->setDefaultAction(a);
    button->setObjectName(a->objectName() + QStringLiteral("Button"));
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    buttons->addWidget(button);
  }
  buttons->addStretch(1);
  problem_ = new QLabel;
  problem_->setObjectName(QStringLiteral("routeEditProblem"));
  problem_->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; }"));
  problem_->setWordWrap(true);
  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addLayout(buttons);
  leftLayout->addWidget(list_, 1);
  leftLayout->addWidget(problem_);

  image_ = new ImageView(tr("Select a waypoint to see its image and features."));
  image_->setObjectName(QStringLiteral("waypointImage"));
  details_ = new QLabel;
  details_->setObjectName(QStringLiteral("waypointDetails"));
  details_->setWordWrap(true);
  kind_ = new QComboBox;
  kind_->setObjectName(QStringLiteral("waypointKind"));
  for (route::WaypointKind k : kKinds) kind_->addItem(waypointKindLabel(k));
  notes_ = new QLineEdit;
  notes_->setObjectName(QStringLiteral("waypointNotes"));
  notes_->setPlaceholderText(tr("Notes about this waypoint (Enter to keep)"));
  auto* form = new QFormLayout;
  form->addRow(tr("Kind:"), kind_);
  form->addRow(tr("Notes:"), notes_);
  warningList_ = new QListWidget;
  warningList_->setObjectName(QStringLiteral("routeWarnings"));
  warningList_->setWordWrap(true);
  warningList_->setMaximumHeight(120);
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->addWidget(image_, 1);
  rightLayout->addWidget(details_);
  rightLayout->addLayout(form);
  rightLayout->addWidget(new QLabel(tr("Checks before a replay:")));
  rightLayout->addWidget(warningList_);

  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(split, 1);

  connect(list_, &QListWidget::currentRowChanged, this, &RouteModeWidget::showWaypoint);
  connect(list_, &WaypointList::moveRequested, this, [this](int from, int to) {
    if (!document_) return;
    QString error;
    const bool ok = document_->moveWaypoint(from, to, &error);
    if (!ok) rebuild(from);  // puts the dragged item back
    report(ok, error);
  });
  connect(kind_, &QComboBox::activated, this,
          [this](int index) { setSelectedKind(kKinds[std::clamp(index, 0, 2)]); });
  connect(notes_, &QLineEdit::editingFinished, this, &RouteModeWidget::commitNotes);
  connect(name_, &QLineEdit::editingFinished, this, &RouteModeWidget::commitName);
  connect(warningList_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    const int waypoint = item->data(Qt::UserRole).toInt();
    if (waypoint >= 0) selectWaypoint(waypoint);
  });
  connect(checks_, &RouteCheckRunner::checked, this, &RouteModeWidget::showWarnings);
  updateActions();
}

QAction* RouteModeWidget::addEditAction(const QString& text, const QString& objectName) {
  auto* action = new QAction(text, this);
  action->setObjectName(objectName);
  list_->addAction(action);
  return action;
}

void RouteModeWidget::setDocument(RouteDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    connect(document_, &RouteDocument::changed, this, &RouteModeWidget::rebuild);
    connect(document_, &RouteDocument::opened, this, [this] { checks_->clearMemo(); });
  }
  rebuild(0);
}

void RouteModeWidget::setRetakeSource(RetakeSource* source) {
  retake_ = source;
  if (retake_)
    connect(retake_, &RetakeSource::availabilityChanged, this, [this] { updateActions(); });
  updateActions();
}

int RouteModeWidget::selectedWaypoint() const { return list_->currentRow(); }
void RouteModeWidget::selectWaypoint(int index) { list_->setCurrentRow(index); }

void RouteModeWidget::rebuild(int focus) {
  problem_->clear();
  if (!document_ || !document_->isOpen()) {
    list_->showRoute({}, -1);
    name_->clear();
    name_->setEnabled(false);
    showWaypoint(-1);
    updateActions();
    return;
  }
  const route::Route& route = document_->route();
  name_->setEnabled(true);
  if (name_->text() != route.name) name_->setText(route.name);
  header_->setText(tr("%n waypoint(s) (%1 stop), %2 m taught", nullptr, int(route.waypoints.size()))
                       .arg(route.count(route::WaypointKind::Stop))
                       .arg(route.taughtLength_m(), 0, 'f', 1) +
                   QStringLiteral(" · ") +
                   tr("camera %1×%2 px, mount %3")
                       .arg(route.camera.width)
                       .arg(route.camera.height)
                       .arg(describeMount(route.camera.mount)));
  header_->setToolTip(document_->path());
  shownWaypoint_ = -1;  // the list's new selection shows it again
  list_->showRoute(route, focus < 0 ? std::max(0, list_->currentRow()) : focus);
  if (list_->currentRow() >= 0) showWaypoint(list_->currentRow());
  scheduleChecks();
  updateActions();
}

void RouteModeWidget::showWaypoint(int index) {
  const route::Route* route = document_ ? &document_->route() : nullptr;
  if (!route || index < 0 || index >= int(route->waypoints.size())) {
    shownWaypoint_ = -1;
    image_->setImage({});
    details_->clear();
    notes_->clear();
    updateActions();
    return;
  }
  const route::Waypoint& w = route->waypoints[size_t(index)];
  if (shownWaypoint_ != index || image_->image().isNull() || featuresPending_) {
    // While a check runs it extracts these features anyway: the image goes up plain now and is
    // drawn again with its features when the check ends, rather than extracting them here, on
    // the GUI thread (SIFT on a large image stalled the window by ~100 ms).
    auto features = memoizedFeatures(w.image, route->features, checks_->memo());
    featuresPending_ = !features && checks_->isBusy();
    if (!features && !featuresPending_) {
      features = checkedFeatures(w.image, route->features, checks_->settings(), checks_->memo());
    }
    image_->setImage(features ? withFeatures(w.image, *features) : matToQImage(w.image));
  }
  shownWaypoint_ = index;
  QString text = tr("Waypoint %1 (%2), taught at %3 s; odometry x %4 m, z %5 m, heading %6°.")
                     .arg(index + 1)
                     .arg(waypointKindLabel(w.kind))
                     .arg(w.t_s, 0, 'f', 1)
                     .arg(w.odometry.x_m, 0, 'f', 2)
                     .arg(w.odometry.z_m, 0, 'f', 2)
                     .arg(w.odometry.heading_deg, 0, 'f', 1);
  if (w.groundTruth) {
    text += QLatin1Char(' ') + tr("True pose x %1 m, z %2 m.")
                                   .arg(w.groundTruth->x_m, 0, 'f', 2)
                                   .arg(w.groundTruth->z_m, 0, 'f', 2);
  }
  details_->setText(text);
  kind_->setCurrentIndex(int(w.kind));
  if (notes_->text() != w.notes) notes_->setText(w.notes);
  updateActions();
}

void RouteModeWidget::updateActions() {
  const bool open = document_ && document_->isOpen();
  const int n = open ? int(document_->route().waypoints.size()) : 0;
  const int sel = list_->currentRow();
  const bool selected = open && sel >= 0 && sel < n;
  delete_->setEnabled(selected && n > 1);
  up_->setEnabled(selected && sel > 0);
  down_->setEnabled(selected && sel + 1 < n);
  for (QAction* a : kindActions_) a->setEnabled(selected);
  kind_->setEnabled(selected);
  notes_->setEnabled(selected);
  const bool canRetake = open && retake_ && retake_->isAvailable();
  insert_->setEnabled(canRetake);
  insert_->setToolTip(canRetake ? tr("Insert the robot's current view after the selected waypoint")
                      : !open   ? tr("No route is open.")
                      : retake_ ? retake_->whyUnavailable()
                                : tr("No robot to retake the image with."));
}

void RouteModeWidget::report(bool ok, const QString& error) {
  problem_->setText(ok ? QString() : error);
  if (!ok) emit message(error);
}

void RouteModeWidget::insertRetake() {
  commitNotes();  // typed notes are kept before another edit changes the selection
  if (!document_ || !document_->isOpen()) return;
  QString error;
  if (!retake_) return report(false, tr("No robot to retake the image with."));
  auto waypoint = retake_->waypointFor(document_->route(), &error);
  if (!waypoint) return report(false, error);
  const route::Route& route = document_->route();
  const int n = int(route.waypoints.size());
  int at = std::clamp(selectedWaypoint() + 1, 0, n);
  // Nothing may follow the final waypoint: a retake after it goes before it.
  if (at == n && n > 0 && route.waypoints.back().kind == route::WaypointKind::Final) at = n - 1;
  report(document_->insertWaypoint(at, std::move(*waypoint), &error), error);
}

void RouteModeWidget::deleteSelected() {
  commitNotes();  // typed notes are kept before another edit changes the selection
  if (!document_) return;
  QString error;
  report(document_->deleteWaypoint(selectedWaypoint(), &error), error);
}

void RouteModeWidget::moveSelected(int by) {
  commitNotes();  // typed notes are kept before another edit changes the selection
  if (!document_) return;
  QString error;
  const int from = selectedWaypoint();
  report(document_->moveWaypoint(from, from + by, &error), error);
}

void RouteModeWidget::setSelectedKind(route::WaypointKind kind) {
  commitNotes();  // typed notes are kept before another edit changes the selection
  if (!document_) return;
  QString error;
  const bool ok = document_->setWaypointKind(selectedWaypoint(), kind, &error);
  if (!ok) showWaypoint(selectedWaypoint());  // the kind box shows the kind it still has
  report(ok, error);
}

void RouteModeWidget::commitNotes() {
  const int index = shownWaypoint_;
  if (!document_ || index < 0 || index >= int(document_->route().waypoints.size())) return;
  if (document_->route().waypoints[size_t(index)].notes == notes_->text()) return;
  QString error;
  report(document_->setWaypointNotes(index, notes_->text(), &error), error);
}

void RouteModeWidget::commitName() {
  if (!document_ || !document_->isOpen() || name_->text() == document_->route().name) return;
  QString error;
  const bool ok = document_->rename(name_->text(), &error);
  if (!ok) name_->setText(document_->route().name);
  report(ok, error);
}

const std::vector<RouteWarning>& RouteModeWidget::warnings() const { return checks_->warnings(); }

void RouteModeWidget::scheduleChecks() {
  checksStale_ = true;
  if (!isVisible() || !document_ || !document_->isOpen()) return;
  checksStale_ = false;
  if (checks_->revision() != document_->revision()) {
    checks_->request(document_->route(), document_->revision());
    warningList_->clear();
    auto* item = new QListWidgetItem(tr("Checking the route…"));
    item->setData(Qt::UserRole, -1);
    warningList_->addItem(item);
  }
}

void RouteModeWidget::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (checksStale_) scheduleChecks();
}

void RouteModeWidget::runChecks() {
  if (!document_ || !document_->isOpen()) return;
  QElapsedTimer clock;
  clock.start();
  checks_->runNow(document_->route(), document_->revision());
  qCDebug(lcUi) << "route checks:" << warnings().size() << "warnings in" << clock.elapsed() << "ms";
}

void RouteModeWidget::waitForChecks() { checks_->waitForIdle(); }

void RouteModeWidget::showWarnings() {
  if (featuresPending_ && shownWaypoint_ >= 0) showWaypoint(shownWaypoint_);
  warningList_->clear();
  if (!document_ || !document_->isOpen()) return;
  for (const RouteWarning& w : checks_->warnings()) {
    auto* item = new QListWidgetItem(w.message);
    item->setData(Qt::UserRole, w.waypoint);
    item->setForeground(QColor(0xb7, 0x1c, 0x1c));
    warningList_->addItem(item);
  }
  if (checks_->warnings().empty()) {
    auto* item = new QListWidgetItem(tr("No problems found."));
    item->setData(Qt::UserRole, -1);
    warningList_->addItem(item);
  }
}

}  // namespace retrace::ui
