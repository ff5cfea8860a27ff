// `retrace match` as a user meets it: the aloe stereo pair, text and JSON, the picture, and the
// refusals with exit code 2.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

namespace {
const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");
const QString kLeft = kData + QStringLiteral("aloeL.jpg");
const QString kRight = kData + QStringLiteral("aloeR.jpg");
}  // namespace

class TestMatchCommand : public QObject {
  Q_OBJECT

 private slots:
  void aloePairPointsRightWithANominalCamera() {
    const auto r = runRetrace({QStringLiteral("match"), kLeft, kRight, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &parseError);
    QVERIFY2(doc.isObject(), qPrintable(parseError.errorString()));
    const QJsonObject o = doc.object();
    for (const char* key :
         {"matches", "inliers", "phi_deg", "yaw_deg", "mean_du_px", "mean_dv_px", "mean_duv_px",
          "calibrated", "nominal_camera", "geometry", "model", "support", "phi_uncertainty_deg"}) {
      QVERIFY2(o.contains(QLatin1String(key)), key);
    }
    QCOMPARE(o.size(), 13);
    // Rectified stereo (the right camera straight to the right): a fundamental matrix, and a
    // homography that explains clearly fewer matches, so the scene is not declared planar.
    QCOMPARE(o.value("geometry").toString(), QStringLiteral("valid"));
    QCOMPARE(o.value("model").toString(), QStringLiteral("fundamental"));
    const QJsonObject support = o.value("support").toObject();
    QCOMPARE(support.value("essential").toInt(), o.value("inliers").toInt());
    QVERIFY(support.value("homography").toInt() < 0.8 * o.value("inliers").toInt());
    qInfo(
        "aloe, sift, nominal camera: %d matches, %d inliers, phi %.2f°, yaw %.2f°, "
        "mean |du| %.2f px, mean |dv| %.2f px",
        o.value("matches").toInt(), o.value("inliers").toInt(), o.value("phi_deg").toDouble(),
        o.value("yaw_deg").toDouble(), o.value("mean_du_px").toDouble(),
        o.value("mean_dv_px").toDouble());
    QVERIFY(o.value("phi_deg").isDouble());
    QVERIFY2(std::abs(o.value("phi_deg").toDouble() - 90.0) < 20.0,
             qPrintable(QString::number(o.value("phi_deg").toDouble())));
    QVERIFY(o.value("nominal_camera").toBool());
    QVERIFY(!o.value("calibrated").toBool());
    QVERIFY(o.value("inliers").toInt() >= 100);
    QVERIFY(o.value("inliers").toInt() <= o.value("matches").toInt());
    QVERIFY(o.value("mean_du_px").toDouble() > 10.0 * o.value("mean_dv_px").toDouble());
  }

  void textOutputHasOneKeyPerLine() {
    const auto r = runRetrace({QStringLiteral("match"), kLeft, kRight, QStringLiteral("--features"),
                               QStringLiteral("orb")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QString text = QString::fromUtf8(r.out);
    for (const char* key : {"matches", "inliers", "phi_deg", "yaw_deg", "mean_du_px", "mean_dv_px",
                            "nominal_camera", "camera", "features", "geometry"}) {
      QVERIFY2(QRegularExpression(QStringLiteral("(^|\\n)%1: \\S").arg(QLatin1String(key)))
                   .match(text)
                   .hasMatch(),
               key);
    }
    QVERIFY(text.contains(QStringLiteral("features: orb\n")));
    QVERIFY(text.contains(QStringLiteral("nominal_camera: true\n")));
    QVERIFY(text.contains(QStringLiteral("camera: nominal")));
    const auto phi = QRegularExpression(QStringLiteral("phi_deg: (-?[0-9.]+)\\n")).match(text);
    QVERIFY(phi.hasMatch());
    QVERIFY2(std::abs(phi.captured(1).toDouble() - 90.0) < 20.0, qPrintable(text));
    QVERIFY(r.err.isEmpty());
  }

  void writesTheMatchPicture() {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("vis.png"));
    const auto r = runRetrace({QStringLiteral("match"), kLeft, kRight, QStringLiteral("--features"),
                               QStringLiteral("akaze"), QStringLiteral("--out"), out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray head = f.read(24);
    QVERIFY(head.startsWith("\x89PNG\r\n\x1a\n"));
    // IHDR: width = both images side by side, height = theirs.
    auto be32 = [&](int at) {
      return (uchar(head[at]) << 24) | (uchar(head[at + 1]) << 16) | (uchar(head[at + 2]) << 8) |
             uchar(head[at + 3]);
    };
    QCOMPARE(be32(16), 2 * 1282);
    QCOMPARE(be32(20), 1110);
    QVERIFY(r.out.contains(("picture: " + out).toUtf8()));
  }

  void usesACameraFile() {
    // OpenCV's calibration of the 640×480 chessboard camera does not fit the 1282×1110 pair.
    const QString k = kData + QStringLiteral("left_intrinsics.yml");
    auto r = runRetrace({QStringLiteral("match"), kLeft, kRight, QStringLiteral("--camera"), k});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("640") && r.err.contains("1282"), r.err.constData());

    // A file for the pair's size is used, calibrated.
    QTemporaryDir dir;
    const QString yml = dir.filePath(QStringLiteral("aloe.yml"));
    QFile f(yml);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "%YAML:1.0\n---\nimage_width: 1282\nimage_height: 1110\n"
        "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
        "   data: [ 1060., 0., 640.5, 0., 1060., 554.5, 0., 0., 1. ]\n");
    f.close();
    r = runRetrace({QStringLiteral("match"), kLeft, kRight, QStringLiteral("--camera"), yml,
                    QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QVERIFY(o.value("calibrated").toBool());
    QVERIFY(!o.value("nominal_camera").toBool());
    QVERIFY2(std::abs(o.value("phi_deg").toDouble() - 90.0) < 20.0,
             qPrintable(QString::number(o.value("phi_deg").toDouble())));
  }

  void refusesBadInput_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("missing image")
        << QStringList{kLeft, QStringLiteral("/nonexistent/B.png")} << "/nonexistent/B.png";
    QTest::newRow("not an image") << QStringList{kData + QStringLiteral("left_intrinsics.yml"),
                                                 kRight}
                                  << "left_intrinsics.yml";
    QTest::newRow("bad camera file")
        << QStringList{kLeft, kRight, QStringLiteral("--camera"), kLeft} << "--camera";
    QTest::newRow("missing camera file") << QStringList{kLeft, kRight, QStringLiteral("--camera"),
                                                        QStringLiteral("/nonexistent/K.yml")}
                                         << "/nonexistent/K.yml";
    QTest::newRow("unknown features")
        << QStringList{kLeft, kRight, QStringLiteral("--features"), QStringLiteral("surf")}
        << "surf";
    QTest::newRow("different sizes")
        << QStringList{kLeft, kData + QStringLiteral("left01.jpg")} << "same size";
    QTest::newRow("one image") << QStringList{kLeft} << "two image";
    QTest::newRow("unwritable picture") << QStringList{kLeft, kRight, QStringLiteral("--out"),
                                                       QStringLiteral("/nonexistent/dir/v.png")}
                                        << "--out";
  }

  void refusesBadInput() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    const auto r = runRetrace(QStringList{QStringLiteral("match")} + arguments);
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.startsWith("retrace match: "), r.err.constData());
    QVERIFY2(r.err.contains(mentions.toUtf8()), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestMatchCommand)
#include "tst_match_command.moc"
