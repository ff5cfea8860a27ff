#include "ui/route/RouteCheckRunner.h"

#include <QPromise>
#include <QThreadPool>
#include <memory>

namespace retrace::ui {

RouteCheckRunner::RouteCheckRunner(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &RouteCheckRunner::onFinished);
}

void RouteCheckRunner::request(const route::Route& route, int revision) {
  onFinished();  // a finished job whose signal is still on its way: adopt it first
  if (!handled_) {
    queued_.emplace(route, revision);
    return;
  }
  start(route, revision);
}

void RouteCheckRunner::runNow(const route::Route& route, int revision) {
  queued_.reset();
  waitForIdle();
  Outcome outcome;
  outcome.warnings = checkRoute(route, settings_, &memo_);
  outcome.memo = memo_;
  outcome.revision = revision;
  adopt(std::move(outcome));
}

void RouteCheckRunner::waitForIdle() {
  while (isBusy()) {
    watcher_.waitForFinished();
    onFinished();  // starts the queued request, if any
  }
}

void RouteCheckRunner::start(route::Route route, int revision) {
  auto promise = std::make_shared<QPromise<Outcome>>();
  handled_ = false;
  watcher_.setFuture(promise->future());
  promise->start();
  QThreadPool::globalInstance()->start(
      [promise, route = std::move(route), memo = memo_, settings = settings_, revision]() mutable {
        Outcome outcome;
        outcome.warnings = checkRoute(route, settings, &memo);
        outcome.memo = std::move(memo);
        outcome.revision = revision;
        promise->addResult(std::move(outcome));
        promise->finish();
      });
}

void RouteCheckRunner::onFinished() {
  if (handled_ || !watcher_.isFinished()) return;
  handled_ = true;
  if (watcher_.future().resultCount() > 0) adopt(watcher_.result());
  if (queued_) {
    auto [route, revision] = std::move(*queued_);
    queued_.reset();
    start(std::move(route), revision);
  }
}

void RouteCheckRunner::adopt(Outcome outcome) {
  for (auto it = outcome.memo.features.cbegin(); it != outcome.memo.features.cend(); ++it) {
    if (!memo_.features.contains(it.key())) memo_.features.insert(it.key(), it.value());
  }
  for (auto it = outcome.memo.matches.cbegin(); it != outcome.memo.matches.cend(); ++it) {
    memo_.matches.insert(it.key(), it.value());
  }
  if (outcome.revision < revision_) return;  // an older route than the warnings shown
  warnings_ = std::move(outcome.warnings);
  revision_ = outcome.revision;
  emit checked();
}

}  // namespace retrace::ui
