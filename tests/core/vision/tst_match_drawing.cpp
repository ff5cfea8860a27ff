// The match picture: both images side by side, inliers green and outliers red.
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>

#include "core/vision/ImageFile.h"
#include "core/vision/MatchDrawing.h"

using namespace retrace::vision;

class TestMatchDrawing : public QObject {
  Q_OBJECT

 private slots:
  void drawsInliersGreenAndOutliersRed() {
    const cv::Mat a(240, 320, CV_8UC1, cv::Scalar(40));
    const cv::Mat b(200, 300, CV_8UC3, cv::Scalar(60, 60, 60));
    // An inlier along row 50 and an outlier along row 150.
    const std::vector<cv::Point2f> pa{{10, 50}, {10, 150}};
    const std::vector<cv::Point2f> pb{{290, 50}, {290, 150}};
    const cv::Mat picture = drawMatchPicture(a, b, pa, pb, {1, 0});
    QCOMPARE(picture.cols, 620);
    QCOMPARE(picture.rows, 240);
    QCOMPARE(picture.type(), CV_8UC3);
    const cv::Vec3b inlier = picture.at<cv::Vec3b>(50, 310);
    const cv::Vec3b outlier = picture.at<cv::Vec3b>(150, 310);
    // Anti-aliased lines: the colour dominates the pixel on the line.
    QVERIFY(inlier[1] > 150 && inlier[0] < 60 && inlier[2] < 60);
    QVERIFY(outlier[2] > 190 && outlier[0] < 60 && outlier[1] < 60);
    // Away from the lines the images are untouched, below the shorter one it is black.
    QCOMPARE(picture.at<cv::Vec3b>(100, 100), cv::Vec3b(40, 40, 40));
    QCOMPARE(picture.at<cv::Vec3b>(100, 500), cv::Vec3b(60, 60, 60));
    QCOMPARE(picture.at<cv::Vec3b>(230, 500), cv::Vec3b(0, 0, 0));
  }

  void writesAndReadsAPng() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pic.png"));
    const cv::Mat picture =
        drawMatchPicture(cv::Mat(20, 30, CV_8UC3, cv::Scalar(1, 2, 3)),
                         cv::Mat(20, 30, CV_8UC3, cv::Scalar(4, 5, 6)), {}, {}, {});
    QString error;
    QVERIFY2(writePng(path, picture, &error), qPrintable(error));
    const cv::Mat back = readImage(path, &error);
    QCOMPARE(back.size(), picture.size());
    QCOMPARE(cv::norm(back, picture, cv::NORM_INF), 0.0);
    QVERIFY(!writePng(dir.filePath(QStringLiteral("no/such/dir/pic.png")), picture, &error));
    QVERIFY(error.contains(QStringLiteral("pic.png")));
    QVERIFY(readImage(dir.filePath(QStringLiteral("missing.png")), &error).empty());
    QVERIFY(error.contains(QStringLiteral("missing.png")));
  }
};

QTEST_GUILESS_MAIN(TestMatchDrawing)
#include "tst_match_drawing.moc"
