// Translations are embedded and picked by language: a known string comes out translated.
#include <QCoreApplication>
#include <QTest>
#include <QTranslator>

#include "ui/Language.h"

class TestLanguage : public QObject {
  Q_OBJECT

 private slots:
  void cleanup() {
    // Drop the translators installed by the previous case.
    for (QTranslator* t : QCoreApplication::instance()->findChildren<QTranslator*>()) {
      QCoreApplication::removeTranslator(t);
      delete t;
    }
  }

  void knownStringIsTranslated_data() {
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("expectedLanguage");
    QTest::addColumn<QString>("expected");
    QTest::newRow("de") << "de"
                        << "de"
                        << "Unterbefehle:";
    QTest::newRow("de_CH falls back to de") << "de_CH"
                                            << "de"
                                            << "Unterbefehle:";
    QTest::newRow("zh_TW") << "zh_TW"
                           << "zh_TW" << QStringLiteral("子命令：");
    QTest::newRow("en") << "en"
                        << "en"
                        << "Subcommands:";
    QTest::newRow("unknown language uses English") << "fr"
                                                   << "en"
                                                   << "Subcommands:";
  }

  void knownStringIsTranslated() {
    QFETCH(QString, language);
    QFETCH(QString, expectedLanguage);
    QFETCH(QString, expected);
    QCOMPARE(retrace::ui::installTranslations(*QCoreApplication::instance(), language),
             expectedLanguage);
    QCOMPARE(QCoreApplication::translate("CommandLine", "Subcommands:"), expected);
  }

  void everyShippedLanguageLoads() {
    for (const QString& language : retrace::ui::availableLanguages()) {
      QCOMPARE(retrace::ui::installTranslations(*QCoreApplication::instance(), language), language);
      cleanup();
    }
  }
};

QTEST_GUILESS_MAIN(TestLanguage)
#include "tst_language.moc"
