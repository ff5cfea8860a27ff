// The one reader of user files (core/InputFile), the image header check (core/vision/
// ImageDecoder) and the guard in front of cv::FileStorage (core/FileStorageText), against the
// crafted files of issue 14: FIFOs, devices, sparse giants, lying image headers, deep nesting.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/FileStorageText.h"
#include "core/InputFile.h"
#include "core/vision/ImageDecoder.h"
#include "tests/support/InputReproducers.h"

using namespace retrace;

class TestInputFiles : public QObject {
  Q_OBJECT

 private slots:
  void init() { QVERIFY(dir_.isValid()); }

  void readsARegularFileWhole() {
    const QString path = dir_.filePath("plain.txt");
    QVERIFY(test::writeBytes(path, "twelve bytes"));
    QString problem;
    const auto bytes = readInputFile(path, 12, &problem);
    QVERIFY2(bytes, qPrintable(problem));
    QCOMPARE(*bytes, QByteArray("twelve bytes"));
  }

  void refusesWhatIsNotARegularFile_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("problem");
    QTest::newRow("FIFO") << "fifo"
                          << "is a FIFO (named pipe), not a regular file";
    QTest::newRow("folder") << "folder"
                            << "is a folder, not a regular file";
    QTest::newRow("link to /dev/zero") << "zero"
                                       << "is a device, not a regular file";
    QTest::newRow("missing") << "missing"
                             << "does not exist";
    QTest::newRow("dangling link") << "dangling"
                                   << "does not exist";
  }

  void refusesWhatIsNotARegularFile() {
    QFETCH(QString, kind);
    QFETCH(QString, problem);
    const QString path = dir_.filePath(kind);
    if (kind == "fifo") QVERIFY(test::makeFifo(path));
    if (kind == "folder") QVERIFY(QDir().mkdir(path));
    if (kind == "zero") QVERIFY(QFile::link("/dev/zero", path));
    if (kind == "dangling") QVERIFY(QFile::link(dir_.filePath("nowhere"), path));
    QString why;
    // A FIFO with no writer must not block (QTest's function timeout is the hang guard).
    QVERIFY(!readInputFile(path, input_limits::kRouteJsonBytes, &why));
    QCOMPARE(why, problem);
  }

  void refusesAFileOverItsLimitBeforeReadingIt() {
    // A 3 GB sparse file: refused from its size, never read (it would take 3 GB of memory).
    const QString path = dir_.filePath("sparse.png");
    QVERIFY(test::makeSparseFile(path, 3 * 1024 * qint64(1024 * 1024)));
    QString why;
    QVERIFY(!readInputFile(path, input_limits::kImageBytes, &why));
    QCOMPARE(why, QStringLiteral("is too large (3221225472 bytes; at most 268435456)"));
    QString problem;
    QVERIFY(vision::readImageFile(path, cv::IMREAD_COLOR, &problem).empty());
    QCOMPARE(problem, why);

    const QString small = dir_.filePath("thirteen.txt");
    QVERIFY(test::writeBytes(small, "thirteen byte"));
    QVERIFY(!readInputFile(small, 12, &why));
    QCOMPARE(why, QStringLiteral("is too large (13 bytes; at most 12)"));
  }

  void headersGiveTheSizeOfEveryFormat_data() {
    QTest::addColumn<QString>("extension");
    QTest::addColumn<QString>("format");
    QTest::addColumn<int>("channels");
    QTest::newRow("png grey") << ".png"
                              << "PNG" << 1;
    QTest::newRow("png colour") << ".png"
                                << "PNG" << 3;
    QTest::newRow("jpeg") << ".jpg"
                          << "JPEG" << 3;
    QTest::newRow("bmp") << ".bmp"
                         << "BMP" << 3;
    QTest::newRow("pgm") << ".pgm"
                         << "PNM" << 1;
    QTest::newRow("ppm") << ".ppm"
                         << "PNM" << 3;
    QTest::newRow("tiff") << ".tiff"
                          << "TIFF" << 3;
    QTest::newRow("webp") << ".webp"
                          << "WebP" << 3;
    QTest::newRow("sun raster") << ".ras"
                                << "Sun raster" << 3;
  }

  void headersGiveTheSizeOfEveryFormat() {
    QFETCH(QString, extension);
    QFETCH(QString, format);
    QFETCH(int, channels);
    const cv::Mat image(37, 53, CV_8UC(channels), cv::Scalar(40, 90, 200));
    std::vector<uchar> encoded;
    QVERIFY(cv::imencode(extension.toStdString(), image, encoded));
    const QByteArray bytes(reinterpret_cast<const char*>(encoded.data()),
                           qsizetype(encoded.size()));
    const auto header = vision::readImageHeader(bytes);
    QVERIFY(header);
    QCOMPARE(QString::fromLatin1(header->format), format);
    QCOMPARE(header->width, 53);
    QCOMPARE(header->height, 37);
    QString problem;
    const cv::Mat decoded = vision::decodeImage(bytes, cv::IMREAD_UNCHANGED, &problem);
    QVERIFY2(!decoded.empty(), qPrintable(problem));
    QCOMPARE(decoded.size(), image.size());
  }

  void refusesAHugeImageFromItsHeader_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("problem");
    QTest::newRow("png 20000x20000")
        << test::pngHeader(20000, 20000)
        << "the PNG image of 20000×20000 pixels is too large (at most 20000 pixels wide and high "
           "and 50 megapixels)";
    QTest::newRow("png 1x4000000000")
        << test::pngHeader(1, 4000000000u)
        << "the PNG image of 1×4000000000 pixels is too large (at most 20000 pixels wide and high "
           "and 50 megapixels)";
    QTest::newRow("jpeg 20000x20000")
        << test::jpegHeader(20000, 20000)
        << "the JPEG image of 20000×20000 pixels is too large (at most 20000 pixels wide and high "
           "and 50 megapixels)";
    QTest::newRow("png 0x10") << test::pngHeader(0, 10)
                              << "not a readable image (its PNG header gives a size of 0×10)";
    QTest::newRow("passwd") << QByteArray("root:x:0:0:root:/root:/bin/bash\n")
                            << "not a readable image (32 bytes; not a PNG, JPEG, BMP, TIFF, WebP, "
                               "PNM or Sun raster file)";
  }

  void refusesAHugeImageFromItsHeader() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, problem);
    QString why;
    QVERIFY(vision::decodeImage(bytes, cv::IMREAD_COLOR, &why).empty());
    QCOMPARE(why, problem);
  }

  void refusesDeepNestingBeforeOpenCvParsesIt_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("problem");
    const QByteArray yaml("%YAML:1.0\n---\n");
    QTest::newRow("flow 100000 deep") << yaml + "a: " + QByteArray(100000, '[')
                                      << "nested too deeply: more than 32 levels by line 3";
    QTest::newRow("json 100000 deep") << "{\"a\": " + QByteArray(100000, '{')
                                      << "nested too deeply: more than 32 levels by line 1";
    QTest::newRow("yaml sequence indicators") << yaml + "a:\n" + QByteArray("- ").repeated(5000)
                                              << "nested too deeply: more than 32 levels by line 4";
    QByteArray indented = yaml;
    for (int i = 0; i < 200; ++i) indented += QByteArray(i, ' ') + "k:\n";
    QTest::newRow("yaml indentation")
        << indented << "nested too deeply: more than 32 levels by line 19";
    QByteArray commented = yaml;  // comments at the margin do not close a level
    for (int i = 0; i < 200; ++i) commented += QByteArray(i + 1, ' ') + "k:\n# note\n";
    QTest::newRow("yaml indentation with comments")
        << commented << "nested too deeply: more than 32 levels by line 33";
    QTest::newRow("xml 50000 deep")
        << "<?xml version=\"1.0\"?>\n" + QByteArray("<a>").repeated(50000)
        << "nested too deeply: more than 32 levels by line 2";
    // Closing brackets inside strings do not hide the depth: every opening counts.
    QTest::newRow("closed in strings") << yaml + "a: " + QByteArray("[ \"]\", ").repeated(300)
                                       << "holds more than 256 opening brackets or XML elements "
                                          "(by line 3)";
    QTest::newRow("xml closed in comments")
        << "<?xml version=\"1.0\"?>\n" + QByteArray("<a><!-- </a> -->").repeated(300)
        << "holds more than 256 opening brackets or XML elements (by line 2)";
  }

  void refusesDeepNestingBeforeOpenCvParsesIt() {
    QFETCH(QByteArray, text);
    QFETCH(QString, problem);
    QCOMPARE(nestingProblem(text).value_or(QString()), problem);
    cv::FileStorage fs;
    QString why;
    QVERIFY(!openFileStorage(fs, text, 1 << 20, &why));
    QCOMPARE(why, problem);
    QVERIFY(!openFileStorage(fs, test::gzip(text), 1 << 20, &why));  // compressed the same
    QCOMPARE(why, problem);
  }

  void opensTheFilesOpenCvWrites_data() {
    QTest::addColumn<QString>("extension");
    QTest::newRow("yaml") << ".yml";
    QTest::newRow("yaml gz") << ".yml.gz";
    QTest::newRow("xml") << ".xml";
    QTest::newRow("json") << ".json";
  }

  void opensTheFilesOpenCvWrites() {
    QFETCH(QString, extension);
    const QString path = dir_.filePath("calibration" + extension);
    {
      cv::FileStorage out(QFile::encodeName(path).toStdString(), cv::FileStorage::WRITE);
      QVERIFY(out.isOpened());
      out << "image_width" << 640 << "camera_matrix" << cv::Mat(cv::Matx33d::eye());
      std::vector<cv::KeyPoint> keypoints(3, cv::KeyPoint(1.f, 2.f, 3.f));
      cv::write(out, "keypoints", keypoints);
      out << "descriptors" << cv::Mat(3, 128, CV_32F, cv::Scalar(0.5));
      out << "nested"
          << "{"
          << "inner"
          << "[" << 1 << 2 << "]"
          << "}";
    }
    QString problem;
    const auto bytes = readInputFile(path, 1 << 20, &problem);
    QVERIFY2(bytes, qPrintable(problem));
    cv::FileStorage in;
    QVERIFY2(openFileStorage(in, *bytes, 1 << 20, &problem), qPrintable(problem));
    QCOMPARE(int(in["image_width"]), 640);
    cv::Mat descriptors;
    in["descriptors"] >> descriptors;
    QCOMPARE(descriptors.rows, 3);
    QCOMPARE(int(in["nested"]["inner"].size()), 2);
  }

  void boundsWhatGzipDataExpandsTo() {
    const QByteArray zeros(1 << 20, '\0');
    QString problem;
    QVERIFY(!gunzipIfCompressed(test::gzip(zeros), 4096, &problem));
    QCOMPARE(problem, QStringLiteral("decompresses to more than 4096 bytes"));
    const auto whole = gunzipIfCompressed(test::gzip(zeros), 1 << 20, &problem);
    QVERIFY2(whole, qPrintable(problem));
    QCOMPARE(whole->size(), zeros.size());
    QVERIFY(!gunzipIfCompressed(test::gzip(zeros).left(40), 1 << 20, &problem));
    QCOMPARE(problem, QStringLiteral("is damaged gzip data (cut short)"));
  }

  void confinesPathsToTheirFolder() {
    const QString folder = dir_.filePath("route.retrace");
    QVERIFY(QDir().mkpath(folder + "/images"));
    QVERIFY(test::writeBytes(folder + "/images/0000.png", "x"));
    QVERIFY(test::writeBytes(dir_.filePath("outside.png"), "x"));
    QVERIFY(QFile::link(folder + "/images/0000.png", folder + "/images/inside.png"));
    QVERIFY(QFile::link("/etc/passwd", folder + "/images/passwd.png"));
    QVERIFY(QFile::link("../../outside.png", folder + "/images/relative.png"));
    QVERIFY(QFile::link("/nonexistent/far", folder + "/images/dangling.png"));
    QVERIFY(QFile::link(dir_.path(), folder + "/up"));

    QVERIFY(!pathOutsideFolder(folder + "/images/0000.png", folder));
    QVERIFY(!pathOutsideFolder(folder + "/images/inside.png", folder));
    QVERIFY(!pathOutsideFolder(folder + "/images/not-yet.png", folder));
    QCOMPARE(pathOutsideFolder(folder + "/images/passwd.png", folder).value_or(""),
             QStringLiteral("/etc/passwd"));
    QCOMPARE(pathOutsideFolder(folder + "/images/relative.png", folder).value_or(""),
             QFileInfo(dir_.filePath("outside.png")).canonicalFilePath());
    QCOMPARE(pathOutsideFolder(folder + "/images/dangling.png", folder).value_or(""),
             QStringLiteral("/nonexistent/far"));
    QVERIFY(pathOutsideFolder(folder + "/up/outside.png", folder));
    // A route folder reached through a link is still itself.
    QVERIFY(QFile::link(folder, dir_.filePath("alias.retrace")));
    QVERIFY(!pathOutsideFolder(dir_.filePath("alias.retrace/images/0000.png"),
                               dir_.filePath("alias.retrace")));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestInputFiles)
#include "tst_input_files.moc"
