#pragma once

#include <QString>

class QWidget;

namespace retrace::ui {

/// Tells the operator that something they asked for was refused (a route that does not open, a
/// save that failed, a start that is not allowed), with `text` naming the file and the problem.
/// The box is window-modal but does not block the caller (it opens and returns); it is named
/// "refusalBox", and a newer refusal replaces an older one of the same window.
void showRefusal(QWidget* parent, const QString& title, const QString& text);

}  // namespace retrace::ui
