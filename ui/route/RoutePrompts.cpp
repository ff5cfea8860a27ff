#include "ui/route/RoutePrompts.h"

#include <QCoreApplication>
#include <QMessageBox>

#include "ui/route/RouteChecks.h"
#include "ui/route/RouteDocument.h"

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(RoutePrompts)
};
}  // namespace

bool settleUnsavedChanges(QWidget* parent, RouteDocument& document) {
  if (!document.isOpen() || !document.isModified()) return true;
  QMessageBox box(QMessageBox::Warning, Tr::tr("Unsaved changes"),
                  Tr::tr("The route \"%1\" has unsaved changes.").arg(document.displayName()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent);
  box.setObjectName(QStringLiteral("unsavedChangesBox"));
  box.setInformativeText(Tr::tr("Save them before going on?"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save: {
      QString error;
      if (document.save(&error)) return true;
      QMessageBox::warning(parent, Tr::tr("Not saved"), error);
      return false;
    }
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

bool confirmReplayDespiteWarnings(QWidget* parent, const route::Route& route) {
  const std::vector<RouteWarning> warnings = checkRoute(route);
  if (warnings.empty()) return true;
  QString list;
  for (const RouteWarning& w : warnings)
    list += QStringLiteral("• ") + w.message + QLatin1Char('\n');
  QMessageBox box(QMessageBox::Warning, Tr::tr("Replay this route?"),
                  QCoreApplication::translate("RoutePrompts",
                                              "The route checks found %n problem(s) that may "
                                              "make the replay fail.",
                                              nullptr, int(warnings.size())),
                  QMessageBox::Yes | QMessageBox::Cancel, parent);
  box.setObjectName(QStringLiteral("replayWarningsBox"));
  box.setInformativeText(Tr::tr("Replay anyway?"));
  box.setDetailedText(list.trimmed());
  box.setDefaultButton(QMessageBox::Cancel);
  return box.exec() == QMessageBox::Yes;
}

}  // namespace retrace::ui
