// Translations are embedded and picked by language: a known string comes out translated, also
// from core and hardware code outside any QObject (the context lupdate records must be the one
// looked up at run time).
#include <QCoreApplication>
#include <QTest>
#include <QTranslator>

#include "core/vision/ImageFile.h"
#include "hardware/Camera.h"
#include "hardware/camera/CameraFactory.h"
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

  void messagesOutsideQObjectsAreTranslated_data() {
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("imageError");
    QTest::addColumn<QString>("cameraError");
    QTest::newRow("de") << "de"
                        << "keine solche Datei"
                        << "unbekannte Option";
    QTest::newRow("zh_TW") << "zh_TW" << QStringLiteral("沒有此檔案")
                           << QStringLiteral("未知的選項");
  }

  void messagesOutsideQObjectsAreTranslated() {
    QFETCH(QString, language);
    QFETCH(QString, imageError);
    QFETCH(QString, cameraError);
    QCOMPARE(retrace::ui::installTranslations(*QCoreApplication::instance(), language), language);
    QString error;
    QVERIFY(retrace::vision::readImage(QStringLiteral("/nonexistent/retrace.png"), &error).empty());
    QVERIFY2(error.contains(imageError), qPrintable(error));
    error.clear();
    QVERIFY(!retrace::hw::makeCamera(QStringLiteral("images:/tmp?colour=1"), {}, &error));
    QVERIFY2(error.contains(cameraError), qPrintable(error));
  }

  void numbersHaveOneDecimalSeparator() {
    // German writes 0,5; the messages (QString::arg) write 0.5: the widgets must agree with them.
    QCOMPARE(retrace::ui::installTranslations(*QCoreApplication::instance(), "de"),
             QStringLiteral("de"));
    QCOMPARE(QLocale().toString(0.5, 'f', 2), QString::number(0.5, 'f', 2));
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
