#include "ui/route/RouteEditCommands.h"

#include <QCoreApplication>
#include <algorithm>

#include "ui/route/RouteDocument.h"

namespace retrace::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("RouteEditCommands", text); }

std::vector<route::Waypoint>::iterator at(route::Route& route, int index) {
  return route.waypoints.begin() + index;
}
}  // namespace

RouteEditCommand::RouteEditCommand(RouteDocument* document, const QString& text)
    : QUndoCommand(text), document_(document) {}

void RouteEditCommand::redo() { document_->applyEdit(*this, false); }
void RouteEditCommand::undo() { document_->applyEdit(*this, true); }

DeleteWaypointCommand::DeleteWaypointCommand(RouteDocument* document, const route::Route& route,
                                             int index)
    : RouteEditCommand(document, tr("Delete waypoint %1").arg(index + 1)),
      index_(index),
      removed_(route.waypoints[size_t(index)]),
      count_(int(route.waypoints.size())) {}

void DeleteWaypointCommand::apply(route::Route& route) const {
  route.waypoints.erase(at(route, index_));
}

void DeleteWaypointCommand::revert(route::Route& route) const {
  route.waypoints.insert(at(route, index_), removed_);
}

int DeleteWaypointCommand::focus(bool undone) const {
  if (undone) return index_;
  return std::min(index_, count_ - 2);  // the waypoint that took its place, else the new last
}

InsertWaypointCommand::InsertWaypointCommand(RouteDocument* document, int index,
                                             route::Waypoint waypoint)
    : RouteEditCommand(document, tr("Insert waypoint %1").arg(index + 1)),
      index_(index),
      waypoint_(std::move(waypoint)) {}

void InsertWaypointCommand::apply(route::Route& route) const {
  route.waypoints.insert(at(route, index_), waypoint_);
}

void InsertWaypointCommand::revert(route::Route& route) const {
  route.waypoints.erase(at(route, index_));
}

int InsertWaypointCommand::focus(bool undone) const { return undone ? index_ - 1 : index_; }

MoveWaypointCommand::MoveWaypointCommand(RouteDocument* document, const route::Route& route,
                                         int from, int to)
    : RouteEditCommand(document, tr("Move waypoint %1 to %2").arg(from + 1).arg(to + 1)),
      from_(from),
      to_(to) {
  original_t_s_ = route.waypoints[size_t(from)].t_s;
  // The neighbours it will have once moved: those at to - 1 and to in the route without it.
  std::vector<double> others;
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    if (int(i) != from) others.push_back(route.waypoints[i].t_s);
  }
  const double low = to > 0 ? others[size_t(to - 1)] : 0.0;
  const double high = size_t(to) < others.size() ? others[size_t(to)] : original_t_s_;
  moved_t_s_ = std::clamp(original_t_s_, low, std::max(low, high));
}

void MoveWaypointCommand::apply(route::Route& route) const {
  route::Waypoint moved = route.waypoints[size_t(from_)];
  route.waypoints.erase(at(route, from_));
  moved.t_s = moved_t_s_;
  route.waypoints.insert(at(route, to_), std::move(moved));
}

void MoveWaypointCommand::revert(route::Route& route) const {
  route::Waypoint moved = route.waypoints[size_t(to_)];
  route.waypoints.erase(at(route, to_));
  moved.t_s = original_t_s_;
  route.waypoints.insert(at(route, from_), std::move(moved));
}

int MoveWaypointCommand::focus(bool undone) const { return undone ? from_ : to_; }

EditWaypointCommand::EditWaypointCommand(RouteDocument* document, const route::Route& route,
                                         int index, route::WaypointKind kind)
    : RouteEditCommand(document,
                       tr("Make waypoint %1 %2").arg(index + 1).arg(route::waypointKindName(kind))),
      index_(index),
      field_(Field::Kind),
      oldKind_(route.waypoints[size_t(index)].kind),
      newKind_(kind) {}

EditWaypointCommand::EditWaypointCommand(RouteDocument* document, const route::Route& route,
                                         int index, const QString& notes)
    : RouteEditCommand(document, tr("Edit the notes of waypoint %1").arg(index + 1)),
      index_(index),
      field_(Field::Notes),
      oldKind_(route.waypoints[size_t(index)].kind),
      newKind_(oldKind_),
      oldNotes_(route.waypoints[size_t(index)].notes),
      newNotes_(notes) {}

void EditWaypointCommand::apply(route::Route& route) const {
  route::Waypoint& w = route.waypoints[size_t(index_)];
  if (field_ == Field::Kind) {
    w.kind = newKind_;
  } else {
    w.notes = newNotes_;
  }
}

void EditWaypointCommand::revert(route::Route& route) const {
  route::Waypoint& w = route.waypoints[size_t(index_)];
  if (field_ == Field::Kind) {
    w.kind = oldKind_;
  } else {
    w.notes = oldNotes_;
  }
}

RenameRouteCommand::RenameRouteCommand(RouteDocument* document, const route::Route& route,
                                       const QString& name)
    : RouteEditCommand(document, tr("Rename the route to %1").arg(name)),
      oldName_(route.name),
      newName_(name) {}

}  // namespace retrace::ui
