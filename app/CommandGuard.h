#pragma once

#include <functional>

namespace retrace::app {

class Console;

/// Runs a subcommand; an exception that escapes it (OpenCV's cv::Exception on an input no check
/// foresaw, std::bad_alloc, any std::exception or anything else thrown) ends it with one line on
/// the console and exit 1 (kExitTaskFailed) rather than std::terminate's abort.
int runGuarded(const std::function<int()>& run, Console& console);

}  // namespace retrace::app
