#include "app/CommandGuard.h"

#include <QCoreApplication>
#include <new>
#include <opencv2/core.hpp>

#include "app/Command.h"
#include "core/Elide.h"

namespace retrace::app {

int runGuarded(const std::function<int()>& run, Console& console) {
  try {
    return run();
  } catch (const cv::Exception& e) {
    return console.fail(
        kExitTaskFailed,
        QCoreApplication::translate("CommandLine", "failed in OpenCV (%1): %2")
            .arg(QString::fromStdString(e.func), elide(QString::fromStdString(e.err))));
  } catch (const std::bad_alloc&) {
    return console.fail(kExitTaskFailed,
                        QCoreApplication::translate("CommandLine", "failed: out of memory"));
  } catch (const std::exception& e) {
    return console.fail(kExitTaskFailed, QCoreApplication::translate("CommandLine", "failed: %1")
                                             .arg(elide(QString::fromLocal8Bit(e.what()))));
  } catch (...) {
    return console.fail(kExitTaskFailed,
                        QCoreApplication::translate("CommandLine", "failed: unknown exception"));
  }
}

}  // namespace retrace::app
