// `retrace route check` validates a QVN route's milestones (teaching.qvn_segments) exactly as
// `retrace replay --method qvn` does: every route the replay refuses, the check refuses with the
// same reason, and durations <= 0 are refused by both (issue 14, item 11).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/RetraceProcess.h"
#include "tests/support/SyntheticRoutes.h"

#include "core/route/RouteStorage.h"

using namespace retrace;
using retrace::test::runRetrace;

namespace {

/// Segments text for a route of three milestones, with `change` applied to segment 1.
QString segmentsText(const QJsonObject& change) {
  QJsonArray segments;
  for (int i = 0; i < 2; ++i) {
    QJsonObject s{{"curvature_per_m", 0.0},
                  {"duration_s", 4.5},
                  {"features", QJsonArray{QJsonArray{10, 12, 11, 13}, QJsonArray{30, 8, 33, 9}}}};
    if (i == 1) {
      for (auto it = change.begin(); it != change.end(); ++it) s.insert(it.key(), it.value());
    }
    segments.append(s);
  }
  return QString::fromUtf8(
      QJsonDocument(QJsonObject{{"segments", segments}}).toJson(QJsonDocument::Compact));
}

}  // namespace

class RouteQvnCheckTest : public QObject {
  Q_OBJECT

 private slots:
  void aGoodQvnRoutePasses() {
    QTemporaryDir dir;
    const QString folder = save(dir, segmentsText({}));
    const auto r = runRetrace({"route", "check", folder});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.contains("method=qvn"));
  }

  void checkRefusesWhatReplayRefuses_data() {
    QTest::addColumn<QString>("segments");
    QTest::addColumn<QString>("message");
    QTest::newRow("zero duration") << segmentsText({{"duration_s", 0}})
                                   << "segment 1: duration_s must be more than 0 s, got 0";
    QTest::newRow("negative duration") << segmentsText({{"duration_s", -3}})
                                       << "segment 1: duration_s must be more than 0 s, got -3";
    QTest::newRow("duration not a number")
        << segmentsText({{"duration_s", "long"}})
        << "segment 1: expected curvature_per_m, duration_s and features";
    QTest::newRow("feature of three")
        << segmentsText({{"features", QJsonArray{QJsonArray{1, 2, 3}}}})
        << "segment 1: a feature must be [u0, v0, u1, v1]";
    QTest::newRow("feature not numbers")
        << segmentsText({{"features", QJsonArray{QJsonArray{1, 2, 3, "x"}}}})
        << "segment 1: a feature's coordinates must be numbers";
    QTest::newRow("one segment too few")
        << QStringLiteral(
               "{\"segments\":[{\"curvature_per_m\":0,\"duration_s\":1,\"features\":[]}]}")
        << "qvn: 1 milestone segments for 3 milestones";
    QTest::newRow("not JSON") << QStringLiteral("{\"segments\": [")
                              << "not valid JSON at character";
    QTest::newRow("an array, not an object")
        << QStringLiteral("[1, 2]") << "teaching.qvn_segments: not a JSON object";
    QTest::newRow("no segments") << QStringLiteral("{}") << "'segments' must be an array";
  }

  void checkRefusesWhatReplayRefuses() {
    QFETCH(QString, segments);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString folder = save(dir, segments);
    const auto check = runRetrace({"route", "check", folder});
    QVERIFY2(!check.crashed, check.err.constData());
    QCOMPARE(check.exitCode, 2);
    QCOMPARE(check.err.count('\n'), 1);
    QVERIFY2(check.err.contains(message.toUtf8()), check.err.constData());
    QVERIFY2(!check.err.contains("no error occurred"), check.err.constData());

    const auto replay = runRetrace({"replay", "--method", "qvn", "--route", folder, "--world",
                                    "builtin:homing-arena", "--out", dir.filePath("run")});
    QVERIFY2(!replay.crashed, replay.err.constData());
    QCOMPARE(replay.exitCode, 2);
    QVERIFY2(replay.err.contains(message.toUtf8()), replay.err.constData());
  }

 private:
  static QString save(const QTemporaryDir& dir, const QString& segments) {
    route::Route route = test::syntheticRoute(3);
    route.teaching.insert(QStringLiteral("method"), QStringLiteral("qvn"));
    route.teaching.insert(QStringLiteral("qvn_segments"), segments);
    const QString folder = dir.filePath(QStringLiteral("qvn.retrace"));
    const auto saved = route::RouteStorage::save(route, folder);
    if (!saved.ok()) qWarning() << test::why(saved);
    return folder;
  }
};

QTEST_GUILESS_MAIN(RouteQvnCheckTest)
#include "tst_route_qvn_check.moc"
