#include "app/CommandLine.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QLoggingCategory>
#include <QRegularExpression>

#include "app/Command.h"
#include "app/CommandGuard.h"

namespace retrace::app {

namespace {

struct GlobalOptions {
  QCommandLineOption help{{QStringLiteral("h"), QStringLiteral("help")},
                          QCoreApplication::translate("CommandLine", "Show this help and exit.")};
  QCommandLineOption version{
      {QStringLiteral("V"), QStringLiteral("version")},
      QCoreApplication::translate("CommandLine", "Show the version of Retrace and exit.")};
  QCommandLineOption verbose{
      QStringLiteral("verbose"),
      QCoreApplication::translate("CommandLine", "Print debug messages of every subsystem.")};
  QCommandLineOption quiet{
      QStringLiteral("quiet"),
      QCoreApplication::translate("CommandLine", "Print errors only, no progress or warnings.")};
  QCommandLineOption lang{
      QStringLiteral("lang"),
      QCoreApplication::translate("CommandLine",
                                  "Language of messages: en, de or zh_TW (default: the system's)."),
      QCoreApplication::translate("CommandLine", "language")};

  void addTo(QCommandLineParser& parser, bool withVersion) const {
    parser.addOption(help);
    if (withVersion) parser.addOption(version);
    parser.addOption(verbose);
    parser.addOption(quiet);
    parser.addOption(lang);
  }
};

QString exitCodeHelp() {
  return QCoreApplication::translate("CommandLine",
                                     "Exit codes:\n"
                                     "  0  success\n"
                                     "  1  the task ran but failed (for example, navigation "
                                     "failed)\n"
                                     "  2  usage error or bad input\n");
}

void applyLogging(const QCommandLineParser& parser, const GlobalOptions& global) {
  qSetMessagePattern(QStringLiteral("%{if-category}%{category}: %{endif}%{message}"));
  if (parser.isSet(global.quiet)) {
    QLoggingCategory::setFilterRules(
        QStringLiteral("retrace.*.debug=false\nretrace.*.info=false\nretrace.*.warning=false\n"
                       "retrace.debug=false\nretrace.info=false\nretrace.warning=false"));
  } else if (parser.isSet(global.verbose)) {
    QLoggingCategory::setFilterRules(QStringLiteral("retrace.*.debug=true\nretrace.debug=true"));
  }
}

Command* findCommand(const std::vector<std::unique_ptr<Command>>& commands, const QString& name) {
  for (const auto& command : commands) {
    if (command->name() == name) return command.get();
  }
  return nullptr;
}

QString topLevelHelp(QCommandLineParser& parser,
                     const std::vector<std::unique_ptr<Command>>& commands) {
  QString text = parser.helpText();
  text += QLatin1Char('\n') + QCoreApplication::translate("CommandLine", "Subcommands:") +
          QLatin1Char('\n');
  qsizetype width = 4;
  for (const auto& command : commands) width = std::max(width, command->name().size());
  text += QStringLiteral("  %1  %2\n")
              .arg(QStringLiteral("help").leftJustified(width),
                   QCoreApplication::translate("CommandLine", "Show the help of a subcommand."));
  for (const auto& command : commands) {
    text +=
        QStringLiteral("  %1  %2\n").arg(command->name().leftJustified(width), command->summary());
  }
  text += QLatin1Char('\n') +
          QCoreApplication::translate("CommandLine",
                                      "Run 'retrace help SUBCOMMAND' for the options of one.") +
          QStringLiteral("\n\n") + exitCodeHelp();
  return text;
}

void setUpCommandParser(QCommandLineParser& parser, const Command& command,
                        const GlobalOptions& global) {
  parser.setApplicationDescription(command.summary());
  global.addTo(parser, false);
  command.addOptions(parser);
}

QString commandHelp(QCommandLineParser& parser, const Command& command) {
  QString text = parser.helpText();
  // Qt writes "Usage: retrace [options]" ("用法：retrace [選項]" in zh_TW); show the subcommand
  // after the program, before the first bracket.
  text.replace(QRegularExpression(QStringLiteral("^([^\\n\\[]*\\S) \\[")),
               QStringLiteral("\\1 ") + command.name() + QStringLiteral(" ["));
  return text + QLatin1Char('\n') + exitCodeHelp();
}

}  // namespace

PreScan preScan(const QStringList& arguments) {
  PreScan scan;
  // Without a subcommand the window opens, unless an option asks for something else (--help,
  // --version) or is wrong: then no QApplication, so nothing but that answer reaches the terminal.
  bool onlyWindowOptions = true;
  for (qsizetype i = 1; i < arguments.size(); ++i) {
    const QString& arg = arguments[i];
    if (arg == QLatin1String("--lang") && i + 1 < arguments.size()) {
      scan.language = arguments[++i];
    } else if (arg.startsWith(QLatin1String("--lang="))) {
      scan.language = arg.mid(7);
    } else if (arg == QLatin1String("--")) {
      break;
    } else if (!arg.startsWith(QLatin1Char('-')) && scan.subcommand.isEmpty()) {
      scan.subcommand = arg;
    } else if (scan.subcommand.isEmpty() && arg != QLatin1String("--verbose") &&
               arg != QLatin1String("--quiet")) {
      onlyWindowOptions = false;
    }
  }
  const auto commands = makeCommands();
  if (scan.subcommand.isEmpty()) {
    scan.needsGui = onlyWindowOptions && findCommand(commands, QStringLiteral("gui")) != nullptr;
  } else if (const Command* command = findCommand(commands, scan.subcommand)) {
    scan.needsGui = command->needsGui();
  }
  return scan;
}

int runCommandLine(const QStringList& arguments) {
  const auto commands = makeCommands();
  const GlobalOptions global;

  QCommandLineParser top;
  top.setApplicationDescription(QCoreApplication::translate(
      "CommandLine",
      "Retrace: visual teach-and-replay navigation for mobile robots.\n"
      "Without a subcommand, retrace opens the graphical application."));
  top.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsPositionalArguments);
  global.addTo(top, true);
  top.addPositionalArgument(
      QStringLiteral("subcommand"),
      QCoreApplication::translate("CommandLine", "The subcommand to run (see below)."),
      QStringLiteral("[subcommand] [arguments...]"));

  Console console{QString()};
  if (!top.parse(arguments)) return console.fail(kExitUsage, top.errorText());
  applyLogging(top, global);
  if (top.isSet(global.version)) {
    console.out() << QCoreApplication::applicationName() << ' '
                  << QCoreApplication::applicationVersion() << Qt::endl;
    return kExitSuccess;
  }

  QStringList rest = top.positionalArguments();
  if (top.isSet(global.help)) {
    console.out() << topLevelHelp(top, commands);
    return kExitSuccess;
  }
  if (rest.isEmpty()) {
    if (Command* gui = findCommand(commands, QStringLiteral("gui"))) {
      rest = QStringList{gui->name()};
    } else {
      console.out() << topLevelHelp(top, commands);
      return kExitSuccess;
    }
  }

  const QString name = rest.takeFirst();
  if (name == QLatin1String("help")) {
    if (rest.isEmpty()) {
      console.out() << topLevelHelp(top, commands);
      return kExitSuccess;
    }
    Command* command = findCommand(commands, rest.first());
    if (!command) {
      return console.fail(kExitUsage, QCoreApplication::translate(
                                          "CommandLine",
                                          "unknown subcommand '%1'; run 'retrace --help' for "
                                          "the list")
                                          .arg(rest.first()));
    }
    QCommandLineParser parser;
    setUpCommandParser(parser, *command, global);
    console.out() << commandHelp(parser, *command);
    return kExitSuccess;
  }

  Command* command = findCommand(commands, name);
  if (!command) {
    return console.fail(
        kExitUsage, QCoreApplication::translate(
                        "CommandLine", "unknown subcommand '%1'; run 'retrace --help' for the list")
                        .arg(name));
  }

  QCommandLineParser parser;
  setUpCommandParser(parser, *command, global);
  Console commandConsole{command->name()};
  if (!parser.parse(QStringList{arguments.first()} + rest)) {
    return commandConsole.fail(kExitUsage, parser.errorText());
  }
  applyLogging(parser, global);
  if (parser.isSet(global.help)) {
    commandConsole.out() << commandHelp(parser, *command);
    return kExitSuccess;
  }
  return runGuarded([&] { return command->run(parser, commandConsole); }, commandConsole);
}

}  // namespace retrace::app
