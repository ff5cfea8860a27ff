#include "ui/RefusalBox.h"

#include <QMessageBox>

namespace retrace::ui {

void showRefusal(QWidget* parent, const QString& title, const QString& text) {
  QWidget* window = parent ? parent->window() : nullptr;
  if (window) {
    for (QMessageBox* old : window->findChildren<QMessageBox*>(QStringLiteral("refusalBox"))) {
      old->close();
    }
  }
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, window);
  box->setObjectName(QStringLiteral("refusalBox"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setTextInteractionFlags(Qt::TextSelectableByMouse);
  box->open();
}

}  // namespace retrace::ui
