#pragma once

class QWidget;

namespace retrace::route {
struct Route;
}

namespace retrace::ui {

class RouteDocument;

/// Before the open route is closed (quit, open another, a newly taught one): with unsaved
/// changes, asks Save / Discard / Cancel. True when the caller may go on (saved, discarded or
/// nothing to save); false on Cancel or when saving failed (the error is shown).
bool settleUnsavedChanges(QWidget* parent, RouteDocument& document);

/// Before a replay starts: runs checkRoute() and, when it warns, lists the warnings and asks
/// whether to replay anyway. True when the replay may start (no warnings, or the operator said
/// yes). For the Replay mode to call from its Start button.
bool confirmReplayDespiteWarnings(QWidget* parent, const route::Route& route);

}  // namespace retrace::ui
