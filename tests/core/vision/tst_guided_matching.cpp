// Guided matching (core/vision/GuidedMatching, FeatureMatcher::rematch): the candidate pairs an
// estimated motion admits, and matching among them.
#include <QTest>
#include <opencv2/core.hpp>
#include <set>

#include "VisionScene.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/FeatureMatcher.h"
#include "core/vision/GuidedMatching.h"
#include "core/vision/ImageFile.h"

using namespace retrace;
using namespace retrace::vision;
using retrace::test::ScenePose;

namespace {

/// The rotation of toCamera() for a camera turned by yaw_deg.
cv::Matx33d cameraRotation(double yaw_deg) {
  const double h = test::toRad(yaw_deg);
  return {std::cos(h), 0, -std::sin(h), 0, 1, 0, std::sin(h), 0, std::cos(h)};
}

cv::Vec3d bearing(const CameraModel& c, const cv::Point2d& p) {
  return {(p.x - c.cx_px) / c.fx_px, (p.y - c.cy_px) / c.fy_px, 1.0};
}

}  // namespace

class TestGuidedMatching : public QObject {
  Q_OBJECT

 private slots:
  void theMotionAdmitsTrueCorrespondencesAndFewOthers() {
    const CameraModel camera = CameraModel::fromFov(320, 240, 62.2, 46.4);
    const ScenePose reference{0.0, 0.0, 0.0}, current{0.25, -1.2, 8.0};
    const auto landmarks = test::landmarksInView(camera, reference, 300, 1.5, 8.0, 11);
    const test::Correspondences c = test::correspond(camera, landmarks, current, reference);
    QVERIFY(c.current.size() > 150);
    std::vector<cv::Vec3d> x1, x2;
    for (std::size_t i = 0; i < c.current.size(); ++i) {
      x1.push_back(bearing(camera, c.currentExact[i]));
      x2.push_back(bearing(camera, c.referenceExact[i]));
    }
    // X_reference = R · X_current + t.
    const cv::Matx33d R = cameraRotation(reference.yaw_deg) * cameraRotation(current.yaw_deg).t();
    const cv::Vec3d t = cameraRotation(reference.yaw_deg) *
                        cv::Vec3d(current.x_m - reference.x_m, 0.0, current.z_m - reference.z_m);
    const double threshold = 2.0 / camera.fx_px;  // 2 px

    const cv::Mat allowed = epipolarCandidates(x1, x2, R, t, threshold);
    QCOMPARE(allowed.type(), CV_8U);
    QCOMPARE(allowed.rows, int(x1.size()));
    QCOMPARE(allowed.cols, int(x2.size()));
    int others = 0;
    for (int i = 0; i < allowed.rows; ++i) {
      QVERIFY2(allowed.at<unsigned char>(i, i) != 0, qPrintable(QString("pair %1").arg(i)));
      for (int j = 0; j < allowed.cols; ++j) others += i != j && allowed.at<unsigned char>(i, j);
    }
    const double share = double(others) / (double(allowed.total()) - allowed.rows);
    qInfo("%d true pairs admitted; %.2f%% of the other pairs", allowed.rows, 100.0 * share);
    QVERIFY2(share < 0.05, qPrintable(QString::number(share)));

    // The same epipolar lines travelled the other way: the true pairs triangulate behind the
    // cameras, and only those without parallax stay admitted.
    const cv::Mat reversed = epipolarCandidates(x1, x2, R, -t, threshold);
    int kept = 0;
    for (int i = 0; i < reversed.rows; ++i) kept += reversed.at<unsigned char>(i, i) != 0;
    QVERIFY2(kept < reversed.rows / 10, qPrintable(QString::number(kept)));

    QVERIFY(epipolarCandidates({}, x2, R, t, threshold).empty());
  }

  void rematchChoosesAmongTheAdmittedPairs() {
    QString error;
    const QString data = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");
    const cv::Mat left = readImage(data + QStringLiteral("left01.jpg"), &error);
    const cv::Mat right = readImage(data + QStringLiteral("right01.jpg"), &error);
    QVERIFY2(!left.empty() && !right.empty(), qPrintable(error));
    FeatureExtractor extractor(FeatureType::Sift);
    const FeatureSet a = extractor.extract(left);
    const FeatureSet b = extractor.extract(right);
    FeatureMatcher matcher;
    const auto all = matcher.match(a, b);
    QVERIFY(all.size() > 50);

    // Every pair admitted: the same matches.
    const cv::Mat everything(int(a.keypoints.size()), int(b.keypoints.size()), CV_8U,
                             cv::Scalar(1));
    const auto same = matcher.rematch(everything);
    QCOMPARE(same.size(), all.size());
    for (std::size_t k = 0; k < all.size(); ++k) {
      QCOMPARE(same[k].queryIdx, all[k].queryIdx);
      QCOMPARE(same[k].trainIdx, all[k].trainIdx);
    }

    // Only pairs on nearly the same row (a rectified stereo pair's epipolar lines): every match
    // admitted, one-to-one, and the row's best among its candidates.
    cv::Mat rows(everything.size(), CV_8U, cv::Scalar(0));
    for (int i = 0; i < rows.rows; ++i) {
      for (int j = 0; j < rows.cols; ++j) {
        rows.at<unsigned char>(i, j) = std::abs(a.keypoints[i].pt.y - b.keypoints[j].pt.y) < 8.f;
      }
    }
    const auto guided = matcher.rematch(rows);
    QVERIFY(!guided.empty());
    cv::Mat d;
    cv::batchDistance(a.descriptors, b.descriptors, d, CV_32F, cv::noArray(), cv::NORM_L2);
    std::set<int> train;
    for (const cv::DMatch& m : guided) {
      QVERIFY(rows.at<unsigned char>(m.queryIdx, m.trainIdx) != 0);
      QVERIFY(train.insert(m.trainIdx).second);
      for (int j = 0; j < rows.cols; ++j) {
        if (rows.at<unsigned char>(m.queryIdx, j))
          QVERIFY(d.at<float>(m.queryIdx, j) >= m.distance);
      }
    }
    qInfo("%zu matches image-wide, %zu among pairs on the same row", all.size(), guided.size());

    // A mask of another shape: nothing.
    QVERIFY(matcher.rematch(cv::Mat(3, 3, CV_8U, cv::Scalar(1))).empty());
  }
};

QTEST_GUILESS_MAIN(TestGuidedMatching)
#include "tst_guided_matching.moc"
