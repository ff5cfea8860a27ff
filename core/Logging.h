#pragma once

#include <QLoggingCategory>

// Logging categories of core; switch them with QT_LOGGING_RULES or retrace --verbose/--quiet.
Q_DECLARE_LOGGING_CATEGORY(lcCore)    // retrace.core
Q_DECLARE_LOGGING_CATEGORY(lcVision)  // retrace.core.vision
Q_DECLARE_LOGGING_CATEGORY(lcHoming)  // retrace.core.homing
Q_DECLARE_LOGGING_CATEGORY(lcRoute)   // retrace.core.route
