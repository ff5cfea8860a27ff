#pragma once

#include <QString>

class QFileDevice;

namespace retrace {

/// True for the errors of a full disk or an exhausted quota (ENOSPC, EDQUOT).
bool isDiskFull(int errorNumber);

/// Why writing `file` failed, as a user reads it: "disk full" when `errorNumber` (errno, saved
/// right after the failed call) says so, else the device's reason, else the system's text for
/// `errorNumber`; never Qt's "Unknown error".
QString writeFailureReason(const QFileDevice& file, int errorNumber);

}  // namespace retrace
