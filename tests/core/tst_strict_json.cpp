// The strict JSON reader every Retrace file goes through (core/StrictJson): what QJsonDocument
// lets through silently — duplicate keys, NUL and other control characters in strings, deep
// nesting — is refused with the JSON path and the line and column (issue 14, items 10 and 13).
#include <QTest>

#include "core/StrictJson.h"

using retrace::parseStrictJsonObject;
using retrace::StrictJsonError;

class StrictJsonTest : public QObject {
  Q_OBJECT

 private slots:
  void acceptsPlainJson() {
    StrictJsonError error;
    const auto o = parseStrictJsonObject(
        "{\"a\": [1, {\"b\": \"x\\ty \\u00e9 \\\"q\\\"\"}], \"c\": {\"a\": 2}, "
        "\"d\": \"\\ud83d\\ude00\"}",
        &error);
    QVERIFY2(o.has_value(), qPrintable(error.problem));
    QCOMPARE(o->value("c").toObject().value("a").toInt(), 2);  // the same key in two objects
    QCOMPARE(o->value("d").toString(), QString::fromUtf8("\xF0\x9F\x98\x80"));
  }

  void refuses_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("problem");
    const int refused = int(StrictJsonError::Kind::Refused);
    QTest::newRow("duplicate image key")
        << QByteArray(
               R"({"waypoints": [{"image": "../../etc/passwd", "image": "images/0000.png"}]})")
        << refused << "waypoints[0].image"
        << "duplicate key \"image\" at line 1, column 46 (first at line 1, column 17)";
    QTest::newRow("duplicate after another key")
        << QByteArray("{\"a\": 1,\n \"b\": 2,\n \"a\": 3}") << refused << "a"
        << "duplicate key \"a\" at line 3, column 2 (first at line 1, column 2)";
    QTest::newRow("duplicate spelt with an escape")
        << QByteArray(R"({"name": 1, "n\u0061me": 2})") << refused << "name"
        << "duplicate key \"name\"";
    QTest::newRow("raw NUL in a value")
        << QByteArray("{\"x\": {\"name\": \"a\0b\"}}", 22) << refused << "x.name"
        << "a raw control character (byte 0x00) in a string at line 1, column 18";
    QTest::newRow("raw newline in a value")
        << QByteArray("{\"name\": \"a\nb\"}") << refused << "name"
        << "a raw control character (byte 0x0a) in a string";
    QTest::newRow("raw NUL in a key") << QByteArray("{\"k\0\": 1}", 9) << refused << ""
                                      << "a raw control character (byte 0x00) in a key";
    QTest::newRow("escaped NUL") << QByteArray(R"({"list": [0, "a\u0000b"]})") << refused
                                 << "list[1]"
                                 << "a NUL character (\\u0000) in a string";
    QTest::newRow("65 levels") << "{\"a\": " + QByteArray(64, '[') + QByteArray(64, ']') + "}"
                               << refused << "a[0][0][0][0]"
                               << "nested deeper than 64";
    QTest::newRow("not JSON") << QByteArray("{\"a\": ") << int(StrictJsonError::Kind::Syntax) << ""
                              << "";
    QTest::newRow("an array") << QByteArray("[1, 2]") << int(StrictJsonError::Kind::NotAnObject)
                              << ""
                              << "not a JSON object";
    QTest::newRow("a long key is cut")
        << "{\"" + QByteArray(100000, 'k') + "\": 1, \"" + QByteArray(100000, 'k') + "\": 2}"
        << refused << QString(80, QLatin1Char('k')) + QStringLiteral("… (100000 characters)")
        << "… (100000 characters)\" at line 1";
  }

  void refuses() {
    QFETCH(QByteArray, text);
    QFETCH(int, kind);
    QFETCH(QString, path);
    QFETCH(QString, problem);
    StrictJsonError error;
    QVERIFY(!parseStrictJsonObject(text, &error));
    QCOMPARE(int(error.kind), kind);
    QVERIFY2(path.isEmpty() ? error.path.isEmpty() : error.path.startsWith(path),
             qPrintable(error.path));
    QVERIFY2(error.problem.contains(problem), qPrintable(error.problem));
    QVERIFY2(!error.problem.contains(QLatin1String("no error occurred")),
             qPrintable(error.problem));
    QVERIFY(error.path.size() < 200 && error.problem.size() < 300);
  }

  void sixtyFourLevelsAreAllowed() {
    const QByteArray text = "{\"a\": " + QByteArray(63, '[') + QByteArray(63, ']') + "}";
    StrictJsonError error;
    QVERIFY2(parseStrictJsonObject(text, &error).has_value(), qPrintable(error.problem));
  }
};

QTEST_GUILESS_MAIN(StrictJsonTest)
#include "tst_strict_json.moc"
