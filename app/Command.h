#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QTextStream>
#include <memory>
#include <vector>

namespace retrace::app {

/// Exit codes of every subcommand, as documented in docs/command-line.md.
enum ExitCode : int {
  kExitSuccess = 0,     ///< the task ran and succeeded
  kExitTaskFailed = 1,  ///< the task ran but failed (e.g. navigation failed)
  kExitUsage = 2,       ///< usage error or bad input
};

/// Standard output and standard error of a running subcommand.
class Console {
 public:
  explicit Console(QString commandName);
  QTextStream& out() { return out_; }
  QTextStream& err() { return err_; }
  /// Prints "retrace COMMAND: message" as one line on stderr and returns `code`.
  int fail(int code, const QString& message);

 private:
  QString commandName_;
  QTextStream out_;
  QTextStream err_;
};

/// A subcommand of `retrace`. Subclasses register themselves with RETRACE_REGISTER_COMMAND.
class Command {
 public:
  virtual ~Command() = default;
  virtual QString name() const = 0;
  /// One translated line for the list in `retrace --help`.
  virtual QString summary() const = 0;
  /// Adds the subcommand's options and positional arguments (--help and the global options are
  /// added by the dispatcher).
  virtual void addOptions(QCommandLineParser& parser) const = 0;
  /// True when the subcommand needs a QApplication (widgets) rather than a QCoreApplication.
  virtual bool needsGui() const { return false; }
  /// Runs the subcommand on parsed arguments and returns an ExitCode.
  virtual int run(const QCommandLineParser& parser, Console& console) = 0;
};

using CommandFactory = std::unique_ptr<Command> (*)();

/// Adds a subcommand to the table that `retrace` dispatches on.
bool registerCommand(CommandFactory factory);

/// Every registered subcommand, sorted by name.
std::vector<std::unique_ptr<Command>> makeCommands();

}  // namespace retrace::app

#define RETRACE_REGISTER_COMMAND(Class)                                                        \
  namespace {                                                                                  \
  const bool registered##Class = ::retrace::app::registerCommand(                              \
      []() -> std::unique_ptr<::retrace::app::Command> { return std::make_unique<Class>(); }); \
  }
