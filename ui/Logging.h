#pragma once

#include <QLoggingCategory>

// Logging categories of ui; switch them with QT_LOGGING_RULES or retrace --verbose/--quiet.
Q_DECLARE_LOGGING_CATEGORY(lcUi)      // retrace.ui
Q_DECLARE_LOGGING_CATEGORY(lcSafety)  // retrace.ui.safety: stops, releases, refusals, fault pauses
