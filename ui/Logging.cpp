#include "ui/Logging.h"

Q_LOGGING_CATEGORY(lcUi, "retrace.ui", QtInfoMsg)
Q_LOGGING_CATEGORY(lcSafety, "retrace.ui.safety", QtInfoMsg)
