// The JSON reproducers of issue 14 (tests/data/reproducers/route-json, world-json, also the fuzz
// corpus seeds): `retrace route check` and `retrace world check` refuse each in one line naming
// the file and the JSON path, with exit 2; the same file without the defect is accepted.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

namespace {

QString reproducer(const QString& format, const QString& name) {
  return retrace::test::sourceDir() + QStringLiteral("/tests/data/reproducers/") + format +
         QLatin1Char('/') + name;
}

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writeAll(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

}  // namespace

class JsonReproducersTest : public QObject {
  Q_OBJECT

 private slots:
  void refusedAndTheFixedFileAccepted_data() {
    QTest::addColumn<QString>("format");
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("message");
    QTest::addColumn<QByteArray>("defect");  // replaced by `fix` gives a good file
    QTest::addColumn<QByteArray>("fix");
    QTest::newRow("route: duplicate image key")
        << "route-json"
        << "duplicate-image-key.json"
        << "route.json: waypoints[0].image: duplicate key \"image\" at line 13"
        << QByteArray(R"("image": "../../etc/passwd", )") << QByteArray();
    QTest::newRow("route: duplicate key spelt with an escape")
        << "route-json"
        << "duplicate-escaped-key.json"
        << "route.json: waypoints[0].image: duplicate key \"image\""
        << QByteArray(R"("\u0069mage": "images/0000.png",)") << QByteArray();
    QTest::newRow("route: raw NUL in the name")
        << "route-json"
        << "raw-nul-in-name.json"
        << "route.json: name: a raw control character (byte 0x00) in a string at line 7"
        << QByteArray(1, '\0') << QByteArray("-");
    QTest::newRow("route: escaped NUL in an image path")
        << "route-json"
        << "escaped-nul-in-image.json"
        << "route.json: waypoints[0].image: a NUL character (\\u0000) in a string"
        << QByteArray(R"(\u0000../../etc/passwd)") << QByteArray();
    QTest::newRow("route: nested 100 deep")
        << "route-json"
        << "deep-nesting.json"
        << "nested deeper than 64" << QByteArray() << QByteArray();
    QTest::newRow("world: duplicate texture")
        << "world-json"
        << "duplicate-texture-key.json"
        << "duplicate-texture-key.json: walls[1].texture: duplicate key \"texture\" at line 10"
        << QByteArray(R"(, "texture": {"kind": "noise", "seed": 9})") << QByteArray();
    QTest::newRow("world: duplicate name")
        << "world-json"
        << "duplicate-top-level-key.json"
        << "duplicate-top-level-key.json: name: duplicate key \"name\" at line 1, column 65"
        << QByteArray(R"(, "name": "Other room")") << QByteArray();
    QTest::newRow("world: raw NUL in the name")
        << "world-json"
        << "raw-nul-in-name.json"
        << "raw-nul-in-name.json: name: a raw control character (byte 0x00) in a string"
        << QByteArray(1, '\0') << QByteArray("-");
    QTest::newRow("world: nested 200 deep")
        << "world-json"
        << "deep-nesting.json"
        << "nested deeper than 64 objects and arrays" << QByteArray() << QByteArray();
  }

  void refusedAndTheFixedFileAccepted() {
    QFETCH(QString, format);
    QFETCH(QString, file);
    QFETCH(QString, message);
    QFETCH(QByteArray, defect);
    QFETCH(QByteArray, fix);
    const QByteArray bytes = readAll(reproducer(format, file));
    QVERIFY2(!bytes.isEmpty(), qPrintable(reproducer(format, file)));
    QTemporaryDir dir;
    QStringList arguments;
    QString target;
    if (format == QLatin1String("route-json")) {
      // A route folder around the file, with the image its waypoint names.
      QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("r.retrace/images")));
      const cv::Mat image(240, 320, CV_8UC1, cv::Scalar(90));
      QVERIFY(cv::imwrite(
          QFile::encodeName(dir.filePath("r.retrace/images/0000.png")).toStdString(), image));
      target = dir.filePath(QStringLiteral("r.retrace/route.json"));
      arguments = QStringList{"route", "check", dir.filePath(QStringLiteral("r.retrace"))};
    } else {
      target = dir.filePath(file);
      arguments = QStringList{"world", "check", target};
    }
    QVERIFY(writeAll(target, bytes));
    const auto refused = runRetrace(arguments);
    QVERIFY2(!refused.crashed, refused.err.constData());
    QCOMPARE(refused.exitCode, 2);
    QCOMPARE(refused.err.count('\n'), 1);
    QVERIFY2(refused.err.contains(message.toUtf8()), refused.err.constData());

    if (defect.isEmpty()) return;  // nesting: no good file hides behind it
    QByteArray fixed = bytes;
    QVERIFY(fixed.contains(defect));
    fixed.replace(defect, fix);
    QVERIFY(writeAll(target, fixed));
    const auto accepted = runRetrace(arguments);
    QVERIFY2(accepted.exitCode == 0, accepted.err.constData());
  }

  /// A 10 MB key or value is quoted cut at 80 characters, not echoed in full.
  void aHugeKeyOrValueIsCut_data() {
    QTest::addColumn<QString>("format");
    QTest::addColumn<QByteArray>("from");  // in the fixed duplicate-name world or image route
    QTest::addColumn<QByteArray>("to");    // HUGE stands for 10 MB of 'k'
    QTest::newRow("route: unknown key")
        << "route-json" << QByteArray(R"("index": 0,)") << QByteArray(R"("index": 0, "HUGE": 1,)");
    QTest::newRow("world: unknown key") << "world-json" << QByteArray(R"("version": 1,)")
                                        << QByteArray(R"("version": 1, "HUGE": 1,)");
    QTest::newRow("world: texture kind")
        << "world-json" << QByteArray(R"("kind": "posters")") << QByteArray(R"("kind": "HUGE")");
  }

  void aHugeKeyOrValueIsCut() {
    QFETCH(QString, format);
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    const bool route = format == QLatin1String("route-json");
    QByteArray bytes = readAll(
        reproducer(format, route ? "duplicate-image-key.json" : "duplicate-top-level-key.json"));
    bytes.replace(route ? QByteArray(R"("image": "../../etc/passwd", )")
                        : QByteArray(R"(, "name": "Other room")"),
                  QByteArray());
    QVERIFY(bytes.contains(from));
    bytes.replace(from, QByteArray(to).replace("HUGE", QByteArray(10'000'000, 'k')));
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("r.retrace")));
    const QString target = dir.filePath(route ? "r.retrace/route.json" : "w.json");
    QVERIFY(writeAll(target, bytes));
    const auto r = runRetrace(route ? QStringList{"route", "check", dir.filePath("r.retrace")}
                                    : QStringList{"world", "check", target});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("… (10000000 characters)"), r.err.left(300).constData());
    QVERIFY2(r.err.size() < 400, r.err.left(300).constData());
  }
};

QTEST_GUILESS_MAIN(JsonReproducersTest)
#include "tst_json_reproducers.moc"
