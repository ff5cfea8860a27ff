#include "ui/route/RouteDocument.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QUndoStack>
#include <algorithm>

#include "core/route/RouteJson.h"
#include "core/route/RouteStorage.h"
#include "ui/route/RouteEditCommands.h"

namespace retrace::ui {

RouteDocument::RouteDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
  connect(undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

RouteDocument::~RouteDocument() = default;

bool RouteDocument::load(const QString& path, QString* error) {
  const route::LoadResult loaded = route::RouteStorage::load(path);
  if (!loaded.ok()) {
    if (error) *error = loaded.error->toString();
    return false;
  }
  reset(QFileInfo(path).absoluteFilePath(), *loaded.route);
  return true;
}

void RouteDocument::reset(const QString& path, route::Route route) {
  const bool wasModified = isModified();
  undo_->clear();  // clean again
  path_ = path;
  route_ = std::move(route);
  ++revision_;
  if (wasModified) emit modifiedChanged(false);
  emit opened(path_);
  emit changed(-1);
}

QString RouteDocument::displayName() const {
  return route_.name.isEmpty() ? QFileInfo(path_).fileName() : route_.name;
}

bool RouteDocument::isModified() const { return !undo_->isClean(); }

QString RouteDocument::operatorField(const QString& field) {
  // "waypoints[2].kind" addresses route.json; the operator reads the list, numbered from 1.
  static const QRegularExpression indexed(QStringLiteral(R"(^waypoints\[(\d+)\]\.?(.*)$)"));
  const QRegularExpressionMatch m = indexed.match(field);
  if (!m.hasMatch()) return field;
  const QString waypoint = tr("waypoint %1").arg(m.captured(1).toInt() + 1);
  return m.captured(2).isEmpty() ? waypoint : waypoint + QStringLiteral(", ") + m.captured(2);
}

bool RouteDocument::validIndex(int index, QString* error) const {
  if (index >= 0 && index < int(route_.waypoints.size())) return true;
  if (error) *error = tr("there is no waypoint %1").arg(index + 1);
  return false;
}

bool RouteDocument::push(std::unique_ptr<RouteEditCommand> command, QString* error) {
  route::Route trial = route_;  // shares the pixels: cheap
  command->apply(trial);
  if (trial == route_) return true;  // no change, nothing to undo
  if (const auto broken = route::validateRoute(trial, displayName())) {
    if (error) {
      const QString field = operatorField(broken->field);
      *error = tr("%1 is not possible: %2")
                   .arg(command->text(), field.isEmpty()
                                             ? broken->problem
                                             : field + QStringLiteral(": ") + broken->problem);
    }
    return false;
  }
  undo_->push(command.release());  // runs redo()
  return true;
}

void RouteDocument::applyEdit(const RouteEditCommand& command, bool undo) {
  if (undo) {
    command.revert(route_);
  } else {
    command.apply(route_);
  }
  ++revision_;
  const int last = int(route_.waypoints.size()) - 1;
  emit changed(std::clamp(command.focus(undo), std::min(0, last), last));
}

bool RouteDocument::deleteWaypoint(int index, QString* error) {
  if (!validIndex(index, error)) return false;
  return push(std::make_unique<DeleteWaypointCommand>(this, route_, index), error);
}

bool RouteDocument::insertWaypoint(int index, route::Waypoint waypoint, QString* error) {
  const int n = int(route_.waypoints.size());
  if (index < 0 || index > n) return validIndex(index, error);
  const double low = index > 0 ? route_.waypoints[size_t(index - 1)].t_s : 0.0;
  const double high = index < n ? route_.waypoints[size_t(index)].t_s : std::max(low, waypoint.t_s);
  waypoint.t_s = std::clamp(waypoint.t_s, low, std::max(low, high));
  waypoint.imageOrigin.reset();  // a new image: no file holds it yet
  return push(std::make_unique<InsertWaypointCommand>(this, index, std::move(waypoint)), error);
}

bool RouteDocument::moveWaypoint(int from, int to, QString* error) {
  if (!validIndex(from, error) || !validIndex(to, error)) return false;
  if (from == to) return true;
  return push(std::make_unique<MoveWaypointCommand>(this, route_, from, to), error);
}

bool RouteDocument::setWaypointKind(int index, route::WaypointKind kind, QString* error) {
  if (!validIndex(index, error)) return false;
  return push(std::make_unique<EditWaypointCommand>(this, route_, index, kind), error);
}

bool RouteDocument::setWaypointNotes(int index, const QString& notes, QString* error) {
  if (!validIndex(index, error)) return false;
  return push(std::make_unique<EditWaypointCommand>(this, route_, index, notes), error);
}

bool RouteDocument::rename(const QString& name, QString* error) {
  return push(std::make_unique<RenameRouteCommand>(this, route_, name.trimmed()), error);
}

bool RouteDocument::save(QString* error) {
  if (!isOpen()) {
    if (error) *error = tr("no route is open");
    return false;
  }
  return saveAs(path_, error);
}

bool RouteDocument::saveAs(const QString& path, QString* error) {
  const route::SaveResult result = route::RouteStorage::save(route_, path);
  if (!result.ok()) {
    if (error) *error = result.error->toString();
    return false;
  }
  route::RouteStorage::adoptSavedImages(route_, result);  // bookkeeping only: not an edit
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (absolute != path_) {
    path_ = absolute;
    emit opened(path_);
  }
  undo_->setClean();
  emit saved(path_);
  return true;
}

}  // namespace retrace::ui
