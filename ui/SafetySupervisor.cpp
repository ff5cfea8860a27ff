#include "ui/SafetySupervisor.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QTimer>

#include "ui/Logging.h"

namespace retrace::ui {

namespace {

/// True for a widget that takes typed text (a space is part of what is typed).
bool takesText(const QWidget* w) {
  if (!w || !w->isEnabled()) return false;
  if (const auto* line = qobject_cast<const QLineEdit*>(w)) return !line->isReadOnly();
  if (const auto* text = qobject_cast<const QTextEdit*>(w)) return !text->isReadOnly();
  if (const auto* plain = qobject_cast<const QPlainTextEdit*>(w)) return !plain->isReadOnly();
  if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(w)) return !spin->isReadOnly();
  if (const auto* combo = qobject_cast<const QComboBox*>(w)) return combo->isEditable();
  return false;
}

QString driverName(RobotDriver d) {
  switch (d) {
    case RobotDriver::Teaching:
      return QStringLiteral("teaching");
    case RobotDriver::Replay:
      return QStringLiteral("the replay");
    case RobotDriver::None:
      break;
  }
  return QStringLiteral("nobody");
}

}  // namespace

SafetySupervisor::SafetySupervisor(QObject* parent) : QObject(parent) {
  // The label of the stop button follows the focus and the robot's motion.
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, &SafetySupervisor::refresh);
  timer->start(200);
}

SafetySupervisor::~SafetySupervisor() { detach(); }

void SafetySupervisor::installKeyFilter() {
  qApp->installEventFilter(this);
  if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance())) {
    connect(app, &QApplication::focusChanged, this, &SafetySupervisor::refresh);
  }
}

void SafetySupervisor::detach() {
  if (qApp) {
    qApp->removeEventFilter(this);
    disconnect(qApp, nullptr, this, nullptr);
  }
  robotMoving_ = nullptr;
}

void SafetySupervisor::setMotionProbe(std::function<bool()> robotMoving) {
  robotMoving_ = std::move(robotMoving);
  refresh();
}

bool SafetySupervisor::spaceIsTyped() const {
  const bool moving = robotMoving_ && robotMoving_();
  return !moving && takesText(QApplication::focusWidget());
}

void SafetySupervisor::refresh() {
  const bool typed = spaceIsTyped();
  if (typed == spaceTyped_) return;
  spaceTyped_ = typed;
  emit spaceIsTypedChanged(typed);
}

bool SafetySupervisor::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::KeyPress) return QObject::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const bool space = key->key() == Qt::Key_Space;
  const bool escape = key->key() == Qt::Key_Escape;
  if (!space && !escape) return false;
  if (key->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) return false;
  const bool moving = robotMoving_ && robotMoving_();
  if (!moving) {
    // At rest, Space is typed into a text field, and Esc closes a dialog or a popup; everywhere
    // else they latch the stop, as they do whenever the robot may be moving.
    if (space && takesText(QApplication::focusWidget())) return false;
    if (escape && (QApplication::activeModalWidget() || QApplication::activePopupWidget()))
      return false;
  }
  // Engaging consumes the key, so it reaches no widget and is acted on once; a held key repeats
  // without logging again.
  if (!key->isAutoRepeat()) {
    engage(space ? QStringLiteral("the Space key") : QStringLiteral("the Esc key"));
  }
  return true;
}

void SafetySupervisor::engage(const QString& by) {
  const bool was = latched_;
  latched_ = true;
  quietRefusalLogged_ = false;
  log(QStringLiteral("emergency stop engaged by %1%2")
          .arg(by, was ? QStringLiteral(" (already latched)") : QString()));
  emit engaged(by);
  if (!was) emit latchedChanged(true);
}

void SafetySupervisor::release() {
  if (!latched_) return;
  latched_ = false;
  quietRefusalLogged_ = false;
  log(QStringLiteral("emergency stop released"));
  emit released();
  emit latchedChanged(false);
}

QString SafetySupervisor::latchedMessage(const QString& action) {
  return tr("%1 is refused: the emergency stop is latched. Press Release stop first, once the "
            "robot's way is clear.")
      .arg(action);
}

QString SafetySupervisor::refusalFor(RobotDriver driver, const QString& action) const {
  if (latched_) return latchedMessage(action);
  if (driver_ != RobotDriver::None && driver_ != driver) {
    return driver_ == RobotDriver::Replay
               ? tr("%1 is refused: a replay is commanding the robot. Stop it in the Replay mode "
                    "first.")
                     .arg(action)
               : tr("%1 is refused: a route is being taught. Finish or discard it in the Teach "
                    "mode first.")
                     .arg(action);
  }
  return {};
}

bool SafetySupervisor::claim(RobotDriver driver, const QString& action, QString* why) {
  if (!permitMotion(driver, action, false, why)) return false;
  if (driver_ != driver) {
    driver_ = driver;
    log(QStringLiteral("%1 commands the robot (%2)").arg(driverName(driver), action));
  }
  return true;
}

bool SafetySupervisor::permitMotion(RobotDriver driver, const QString& action, bool quiet,
                                    QString* why) {
  const QString refusal = refusalFor(driver, action);
  if (refusal.isEmpty()) return true;
  if (why) *why = refusal;
  if (quiet && quietRefusalLogged_) return false;
  log(QStringLiteral("refused: %1 (%2)")
          .arg(action, latched_
                           ? QStringLiteral("stop latched")
                           : QStringLiteral("%1 commands the robot").arg(driverName(driver_))));
  if (quiet) {
    quietRefusalLogged_ = true;
  } else {
    emit refused(refusal);
  }
  return false;
}

void SafetySupervisor::relinquish(RobotDriver driver) {
  if (driver_ != driver) return;
  driver_ = RobotDriver::None;
  quietRefusalLogged_ = false;
  log(QStringLiteral("%1 no longer commands the robot").arg(driverName(driver)));
}

void SafetySupervisor::note(const QString& event) { log(event); }

void SafetySupervisor::beginRunLog(const QString& folder) {
  endRunLog();
  if (folder.isEmpty() || !QDir().mkpath(folder)) return;
  runLog_ = std::make_unique<QFile>(QDir(folder).filePath(QStringLiteral("safety.log")));
  if (!runLog_->open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text)) {
    qCWarning(lcSafety) << "safety log not kept:" << runLog_->fileName() << runLog_->errorString();
    runLog_.reset();
  }
}

void SafetySupervisor::endRunLog() { runLog_.reset(); }

void SafetySupervisor::log(const QString& event) {
  const QString line =
      QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs) + QStringLiteral("  ") + event;
  events_.append(line);
  qCInfo(lcSafety).noquote() << event;
  if (runLog_) {
    runLog_->write(line.toUtf8() + '\n');
    runLog_->flush();  // a crash keeps what happened up to it
  }
}

}  // namespace retrace::ui
