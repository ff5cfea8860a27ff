#include "ui/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

#include "ui/Logging.h"

namespace retrace::ui {

QStringList availableLanguages() { return {QStringLiteral("de"), QStringLiteral("zh_TW")}; }

QString installTranslations(QCoreApplication& app, const QString& language) {
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  // One decimal separator in everything the operator reads: the messages format their numbers
  // with QString::arg (a point, whatever the language), so the widgets' numbers (spin boxes,
  // sliders' labels) use the same C number format; texts are translated all the same.
  QLocale::setDefault(QLocale::c());
  if (locale.language() == QLocale::English || locale.language() == QLocale::C) {
    return QStringLiteral("en");
  }
  auto* own = new QTranslator(&app);
  // QTranslator::load(locale, ...) tries the locale's UI languages in order ("zh_TW", "zh", ...).
  if (!own->load(locale, QStringLiteral("retrace"), QStringLiteral("_"),
                 QStringLiteral(":/i18n"))) {
    qCInfo(lcUi) << "no Retrace translation for" << locale.name() << "- using English";
    delete own;
    return QStringLiteral("en");
  }
  app.installTranslator(own);
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    app.installTranslator(qt);
  } else {
    delete qt;
  }
  const QString file = own->filePath();
  const qsizetype start = file.lastIndexOf(QLatin1String("retrace_")) + 8;
  return file.mid(start, file.size() - start - 3);
}

}  // namespace retrace::ui
