#include "app/Command.h"

#include <algorithm>
#include <cstdio>

namespace retrace::app {

namespace {
std::vector<CommandFactory>& factories() {
  static std::vector<CommandFactory> table;
  return table;
}
}  // namespace

Console::Console(QString commandName)
    : commandName_(std::move(commandName)), out_(stdout), err_(stderr) {}

int Console::fail(int code, const QString& message) {
  out_.flush();
  QString line = message.simplified();
  err_ << "retrace";
  if (!commandName_.isEmpty()) err_ << ' ' << commandName_;
  err_ << ": " << line << Qt::endl;
  return code;
}

bool registerCommand(CommandFactory factory) {
  factories().push_back(factory);
  return true;
}

std::vector<std::unique_ptr<Command>> makeCommands() {
  std::vector<std::unique_ptr<Command>> commands;
  for (CommandFactory factory : factories()) commands.push_back(factory());
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a->name() < b->name(); });
  return commands;
}

}  // namespace retrace::app
