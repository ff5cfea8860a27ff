#pragma once

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace retrace::ui {

/// Languages Retrace ships translations for, as locale names ("de", "zh_TW"); English is built in.
QStringList availableLanguages();

/// Installs Qt's and Retrace's translators on `app` for `language` ("de", "zh_TW", "en", or a
/// locale name such as "de_CH"); an empty `language` means the system locale. Returns the language
/// whose translation was installed, or "en" when the source strings are used.
QString installTranslations(QCoreApplication& app, const QString& language);

}  // namespace retrace::ui
