#pragma once

#include <QLoggingCategory>

// Logging categories of hardware; switch them with QT_LOGGING_RULES or retrace --verbose/--quiet.
Q_DECLARE_LOGGING_CATEGORY(lcHardware)  // retrace.hardware
Q_DECLARE_LOGGING_CATEGORY(lcSim)       // retrace.hardware.sim
Q_DECLARE_LOGGING_CATEGORY(lcSerial)    // retrace.hardware.serial
Q_DECLARE_LOGGING_CATEGORY(lcCamera)    // retrace.hardware.camera
