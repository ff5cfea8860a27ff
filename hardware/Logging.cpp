#include "hardware/Logging.h"

Q_LOGGING_CATEGORY(lcHardware, "retrace.hardware", QtInfoMsg)
Q_LOGGING_CATEGORY(lcSim, "retrace.hardware.sim", QtInfoMsg)
Q_LOGGING_CATEGORY(lcSerial, "retrace.hardware.serial", QtInfoMsg)
Q_LOGGING_CATEGORY(lcCamera, "retrace.hardware.camera", QtInfoMsg)
