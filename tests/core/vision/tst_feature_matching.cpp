// Extraction and matching on a real stereo pair (OpenCV's aloeL/aloeR, the right camera displaced
// sideways), for each feature type, and the properties of the matcher itself.
#include <QTest>
#include <opencv2/imgproc.hpp>
#include <set>

#include "core/vision/FeatureExtractor.h"
#include "core/vision/FeatureMatcher.h"
#include "core/vision/ImageFile.h"
#include "core/vision/MotionEstimator.h"

using namespace retrace;
using namespace retrace::vision;

Q_DECLARE_METATYPE(retrace::vision::FeatureType)

namespace {
const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");

/// The pair at half resolution (641×555), to keep the test quick under the sanitizers.
cv::Mat load(const QString& name) {
  QString error;
  cv::Mat image = readImage(kData + name, &error);
  if (image.empty()) qWarning("%s", qPrintable(error));
  cv::Mat half;
  if (!image.empty()) cv::resize(image, half, {}, 0.5, 0.5, cv::INTER_AREA);
  return half;
}
}  // namespace

class TestFeatureMatching : public QObject {
  Q_OBJECT

  cv::Mat left_, right_;

 private slots:
  void initTestCase() {
    left_ = load(QStringLiteral("aloeL.jpg"));
    right_ = load(QStringLiteral("aloeR.jpg"));
    QVERIFY(!left_.empty() && !right_.empty());
  }

  void stereoPairGivesHealthyInliers_data() {
    QTest::addColumn<FeatureType>("type");
    QTest::addColumn<int>("minInliers");
    QTest::newRow("sift") << FeatureType::Sift << 150;
    QTest::newRow("orb") << FeatureType::Orb << 150;
    QTest::newRow("akaze") << FeatureType::Akaze << 150;
  }

  void stereoPairGivesHealthyInliers() {
    QFETCH(FeatureType, type);
    QFETCH(int, minInliers);
    MotionEstimatorSettings settings;
    settings.features.type = type;
    MotionEstimator estimator(std::nullopt, settings);  // uncalibrated: nominal camera
    const ReferenceFeatures reference = estimator.makeReference(right_);
    QCOMPARE(reference.type(), type);
    QCOMPARE(reference.imageSize(), right_.size());
    QVERIFY(reference.features().keypoints.size() > 300);
    QCOMPARE(reference.points().size(), reference.features().keypoints.size());

    const MotionResult r = estimator.estimate(left_, reference);
    const MotionEstimate& e = r.estimate;
    qInfo("%s: %d matches, %d inliers, phi %.1f°, yaw %.1f°, mean |du| %.1f px, |dv| %.1f px",
          qPrintable(featureTypeName(type)), e.matches, e.inliers, e.phi_deg, e.yaw_deg,
          e.mean_du_px, e.mean_dv_px);
    QVERIFY2(e.geometryValid, qPrintable(describeProblem(r.problem)));
    QVERIFY(!e.calibrated);
    QVERIFY2(e.inliers >= minInliers, qPrintable(QString::number(e.inliers)));
    QVERIFY(e.inliers >= 0.6 * e.matches);
    QCOMPARE(int(r.matches.size()), e.matches);
    // aloeR lies to the right of aloeL: the scene sits further right in aloeL, rows agree.
    QVERIFY2(std::abs(e.phi_deg - 90.0) < 20.0, qPrintable(QString::number(e.phi_deg)));
    QVERIFY(e.median_du_px > 10.0);
    QVERIFY(e.mean_dv_px < 2.0);
    QVERIFY(e.mean_du_px > 10.0 * e.mean_dv_px);
  }

  void matchesAreMutualAndPassTheRatioTest() {
    FeatureExtractor extractor(FeatureType::Sift);
    const FeatureSet a = extractor.extract(left_);
    const FeatureSet b = extractor.extract(right_);
    FeatureMatcher matcher;
    const auto matches = matcher.match(a, b);
    QVERIFY(matches.size() > 200);
    std::set<int> train;
    for (const cv::DMatch& m : matches) QVERIFY(train.insert(m.trainIdx).second);  // one-to-one

    // Compare with a plain nearest-neighbour search on a sample of rows.
    cv::Mat d;
    cv::batchDistance(a.descriptors, b.descriptors, d, CV_32F, cv::noArray(), cv::NORM_L2);
    std::set<int> matchedQueries;
    for (const cv::DMatch& m : matches) matchedQueries.insert(m.queryIdx);
    for (int i = 0; i < a.descriptors.rows; i += 7) {
      cv::Mat row = d.row(i).clone();
      double best;
      cv::Point at;
      cv::minMaxLoc(row, &best, nullptr, &at);
      row.at<float>(at) = std::numeric_limits<float>::max();
      double second;
      cv::minMaxLoc(row, &second);
      double columnBest;
      cv::Point columnAt;
      cv::minMaxLoc(d.col(at.x), &columnBest, nullptr, &columnAt);
      const bool expected = best < 0.8 * second && columnAt.y == i;
      QCOMPARE(matchedQueries.count(i) == 1, expected);
    }

    // Without the mutual check, more matches; a stricter ratio, fewer.
    FeatureMatcher loose({0.8, false});
    FeatureMatcher strict({0.6, true});
    QVERIFY(loose.match(a, b).size() > matches.size());
    QVERIFY(strict.match(a, b).size() < matches.size());
  }

  void differentTypesDoNotMatch() {
    FeatureExtractor sift(FeatureType::Sift);
    FeatureExtractor orb(FeatureType::Orb);
    const FeatureSet a = sift.extract(left_);
    const FeatureSet b = orb.extract(right_);
    QVERIFY(!a.empty() && !b.empty());
    FeatureMatcher matcher;
    QVERIFY(matcher.match(a, b).empty());
    QCOMPARE(estimateMotion(a, b, nullptr).problem, MotionProblem::TypeMismatch);
  }

  void anImageAgainstItselfIsAtTheWaypoint() {
    MotionEstimator estimator(std::nullopt);
    cv::Mat grey;
    cv::cvtColor(left_, grey, cv::COLOR_BGR2GRAY);  // grey input works the same
    const ReferenceFeatures reference = estimator.makeReference(left_);
    const MotionResult r = estimator.estimate(grey, reference);
    QVERIFY(r.estimate.matches > 0.9 * reference.features().keypoints.size());
    QCOMPARE(r.estimate.mean_du_px, 0.0);
    QCOMPARE(r.estimate.mean_dv_px, 0.0);
    QVERIFY(r.shortBaseline() || !r.estimate.geometryValid);
  }

  void refusesImagesOfAnotherSize() {
    MotionEstimator estimator(std::nullopt);
    const ReferenceFeatures reference = estimator.makeReference(right_);
    cv::Mat smaller;
    cv::resize(left_, smaller, {}, 0.5, 0.5);
    const MotionResult r = estimator.estimate(smaller, reference);
    QCOMPARE(r.problem, MotionProblem::SizeMismatch);
    QVERIFY(!r.estimate.geometryValid);
    QVERIFY(FeatureExtractor().extract(cv::Mat()).empty());
  }
};

QTEST_GUILESS_MAIN(TestFeatureMatching)
#include "tst_feature_matching.moc"
