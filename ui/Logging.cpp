#include "ui/Logging.h"

Q_LOGGING_CATEGORY(lcUi, "retrace.ui", QtInfoMsg)
