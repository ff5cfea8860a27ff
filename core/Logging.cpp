#include "core/Logging.h"

Q_LOGGING_CATEGORY(lcCore, "retrace.core", QtInfoMsg)
Q_LOGGING_CATEGORY(lcVision, "retrace.core.vision", QtInfoMsg)
Q_LOGGING_CATEGORY(lcHoming, "retrace.core.homing", QtInfoMsg)
Q_LOGGING_CATEGORY(lcRoute, "retrace.core.route", QtInfoMsg)
