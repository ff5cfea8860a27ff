// A JPEG cut short decodes without an error (libjpeg fills the rest with grey and only warns), so
// `retrace match` compared half an image silently. Reading refuses it, naming the file
// (issue 14, item 12).
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "core/vision/ImageFile.h"
#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

namespace {
const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");

/// The first `fraction` of the aloe JPEG, written to `dir`.
QString truncatedCopy(const QTemporaryDir& dir, const QString& name, double fraction) {
  QFile source(kData + name);
  if (!source.open(QIODevice::ReadOnly)) return {};
  const QByteArray bytes = source.readAll();
  const QString path = dir.filePath(QStringLiteral("cut-") + name);
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(bytes.left(qsizetype(double(bytes.size()) * fraction)));
  return path;
}
}  // namespace

class TruncatedImagesTest : public QObject {
  Q_OBJECT

 private slots:
  void aWholeJpegIsRead() {
    QString error;
    const cv::Mat image = retrace::vision::readImage(kData + QStringLiteral("aloeL.jpg"), &error);
    QVERIFY2(!image.empty(), qPrintable(error));
  }

  void aTruncatedJpegIsRefused_data() {
    QTest::addColumn<double>("fraction");
    QTest::newRow("half") << 0.5;
    QTest::newRow("all but the last 0.05 %") << 0.9995;
    QTest::newRow("a tenth") << 0.1;
  }

  void aTruncatedJpegIsRefused() {
    QFETCH(double, fraction);
    QTemporaryDir dir;
    const QString cut = truncatedCopy(dir, QStringLiteral("aloeR.jpg"), fraction);
    QVERIFY(!cut.isEmpty());
    QString error;
    QVERIFY(retrace::vision::readImage(cut, &error).empty());
    QVERIFY2(error.startsWith(cut + QStringLiteral(": ")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("truncated")), qPrintable(error));
  }

  void matchRefusesATruncatedJpeg() {
    QTemporaryDir dir;
    const QString cut = truncatedCopy(dir, QStringLiteral("aloeR.jpg"), 0.6);
    const auto r = runRetrace({QStringLiteral("match"), kData + QStringLiteral("aloeL.jpg"), cut});
    QVERIFY2(!r.crashed, r.err.constData());
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QVERIFY2(r.err.contains((cut + QStringLiteral(": the JPEG file is truncated")).toUtf8()),
             r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TruncatedImagesTest)
#include "tst_truncated_images.moc"
