#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>

class QFile;
class QWidget;

namespace retrace::ui {

/// Who commands the robot: one of them at a time.
enum class RobotDriver { None, Teaching, Replay };

/// The window's safety rules in one place, so that every screen obeys the same ones:
/// - the emergency stop (Space and Esc from every widget, dialog and mode, and the button) is
///   latched until the operator presses Release stop; while it is latched, Start, Resume and
///   teaching motion are refused with a message that names "Release stop";
/// - only one of teaching and a replay commands the robot; the other is refused;
/// - every safety event is logged in `retrace.ui.safety` and, during a replay, appended to
///   safety.log in the replay's folder.
/// Space stays a typed space only in a text field while the robot is not moving; the emergency
/// stop button says so when that is the case.
class SafetySupervisor : public QObject {
  Q_OBJECT

 public:
  explicit SafetySupervisor(QObject* parent = nullptr);
  ~SafetySupervisor() override;

  /// Filters every key event of the application (the emergency stop keys win over any widget).
  void installKeyFilter();
  /// Stops filtering and probing: the window that owns the probe is going away.
  void detach();
  /// Tells whether the robot may be moving now (a replay running, the operator driving).
  void setMotionProbe(std::function<bool()> robotMoving);

  bool isLatched() const { return latched_; }
  RobotDriver driver() const { return driver_; }
  /// True when Space, typed now, would go into the focused text field rather than stop the robot.
  bool spaceIsTyped() const;

  /// Latches the emergency stop; `by` says what pressed it (logged). Emits engaged() always, so
  /// that a second press stops the robot again.
  void engage(const QString& by);
  /// Releases the latch (the robot stays stopped until the operator moves it).
  void release();

  /// May `driver` start commanding the robot for `action` (e.g. "Start")? False, with refused(),
  /// *why and a log line, while the stop is latched or the other driver commands the robot; true
  /// claims the robot for `driver` until relinquish().
  bool claim(RobotDriver driver, const QString& action, QString* why = nullptr);
  /// May `driver` (which may already hold the robot) move it now for `action`? As claim(), but
  /// does not claim; `quiet` refusals (joystick moves) are logged once per latch and not emitted:
  /// the caller shows *why where the operator looks.
  bool permitMotion(RobotDriver driver, const QString& action, bool quiet = false,
                    QString* why = nullptr);
  /// `driver` no longer commands the robot.
  void relinquish(RobotDriver driver);

  /// A safety event that is not a stop, a release or a refusal (a fault pause, a resume...).
  void note(const QString& event);
  /// From now on, events are also appended to `folder`/safety.log (empty folder: no file).
  void beginRunLog(const QString& folder);
  void endRunLog();
  /// Every event of this session, oldest first, each as "TIME  EVENT".
  const QStringList& events() const { return events_; }

  /// The message a refusal shows while the stop is latched.
  static QString latchedMessage(const QString& action);

 signals:
  void engaged(const QString& by);
  void released();
  void latchedChanged(bool latched);
  /// An action was refused; `message` says why and what to do.
  void refused(const QString& message);
  /// Whether Space types into the focused text field changed (for the button's label).
  void spaceIsTypedChanged(bool typed);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void log(const QString& event);
  void refresh();
  QString refusalFor(RobotDriver driver, const QString& action) const;

  std::function<bool()> robotMoving_;
  bool latched_ = false;
  bool quietRefusalLogged_ = false;
  bool spaceTyped_ = false;
  RobotDriver driver_ = RobotDriver::None;
  QStringList events_;
  std::unique_ptr<QFile> runLog_;
};

}  // namespace retrace::ui
