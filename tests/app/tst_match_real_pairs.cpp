// `retrace match` on real photographs with known motion: opencv-doc's stereo pairs left/right
// 01…07. The ground truth is this test's own stereo calibration of the rig (cv::stereoCalibrate
// on the chessboards of those seven pairs): the right camera sits 3.35 squares straight to the
// right, φ = 90.2°, yaw = 0.0°. Every confident answer must be within 5° in φ and 3° in yaw, and
// at most one pair may be declared unreliable. With the left camera's calibration for both images
// (the right camera's principal point is 11 px lower) no level motion fits: every answer must
// then be unreliable or right, never confidently wrong. Pairs 08…14, on which nothing was tuned,
// are the independent check and must meet the same bar.
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/vision/CameraFile.h"
#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

namespace {

const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");
const QStringList kDevelopment{"01", "02", "03", "04", "05", "06", "07"};
const QStringList kIndependent{"08", "09", "11", "12", "13", "14"};  // opencv-doc has no 10
constexpr double kToDeg = 180.0 / std::numbers::pi;

QString image(const QString& side, const QString& pair) {
  return kData + side + pair + QStringLiteral(".jpg");
}

struct Answer {
  bool confident = false;
  double phi_deg = 0.0;
  double yaw_deg = 0.0;
  QString geometry;
  QString model;
};

Answer match(const QString& pair, const QStringList& cameraArguments) {
  QStringList arguments{QStringLiteral("match"), image(QStringLiteral("left"), pair),
                        image(QStringLiteral("right"), pair), QStringLiteral("--json")};
  arguments << cameraArguments;
  const auto r = runRetrace(arguments, 120000);
  Answer a;
  const QJsonObject o = QJsonDocument::fromJson(r.out).object();
  a.geometry = o.value(QStringLiteral("geometry")).toString();
  a.model = o.value(QStringLiteral("model")).toString();
  a.confident = r.exitCode == 0 && a.geometry == QLatin1String("valid") &&
                o.value(QStringLiteral("phi_deg")).isDouble();
  a.phi_deg = o.value(QStringLiteral("phi_deg")).toDouble();
  a.yaw_deg = o.value(QStringLiteral("yaw_deg")).toDouble();
  if (a.geometry.isEmpty()) a.geometry = QString::fromUtf8(r.err).trimmed();
  return a;
}

/// OpenCV's default pipeline on the pair, for the table: SIFT, the ratio test, each camera's
/// cv::undistortPoints, findEssentialMat (RANSAC, 1 px) and recoverPose.
Answer openCvDefault(const QString& pair, const cv::Matx33d& K1, const cv::Mat& D1,
                     const cv::Matx33d& K2, const cv::Mat& D2) {
  const cv::Mat a =
      cv::imread(image(QStringLiteral("left"), pair).toStdString(), cv::IMREAD_GRAYSCALE);
  const cv::Mat b =
      cv::imread(image(QStringLiteral("right"), pair).toStdString(), cv::IMREAD_GRAYSCALE);
  auto sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  sift->detectAndCompute(a, cv::noArray(), ka, da);
  sift->detectAndCompute(b, cv::noArray(), kb, db);
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_L2).knnMatch(da, db, knn, 2);
  std::vector<cv::Point2f> pa, pb;
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) {
      pa.push_back(ka[size_t(m[0].queryIdx)].pt);
      pb.push_back(kb[size_t(m[0].trainIdx)].pt);
    }
  }
  std::vector<cv::Point2f> na, nb;
  cv::undistortPoints(pa, na, K1, D1);
  cv::undistortPoints(pb, nb, K2, D2);
  cv::Mat mask, R, t;
  const cv::Mat E = cv::findEssentialMat(na, nb, cv::Mat::eye(3, 3, CV_64F), cv::RANSAC, 0.999,
                                         1.0 / K1(0, 0), mask);
  Answer answer;
  if (E.rows < 3) return answer;
  cv::recoverPose(E.rowRange(0, 3), na, nb, cv::Mat::eye(3, 3, CV_64F), R, t, mask);
  const cv::Matx33d Rm(R);
  const cv::Vec3d c = -(Rm.t() * cv::Vec3d(t));
  answer.confident = true;
  answer.phi_deg = std::atan2(c[0], c[2]) * kToDeg;
  answer.yaw_deg = std::atan2(Rm(2, 0), Rm(2, 2)) * kToDeg;
  return answer;
}

double angleError(double a_deg, double b_deg) {
  return std::abs(std::remainder(a_deg - b_deg, 360.0));
}

}  // namespace

class TestMatchRealPairs : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // The rig's calibration from the seven development pairs.
    const cv::Size board(9, 6);
    std::vector<cv::Point3f> corners3d;
    for (int y = 0; y < board.height; ++y) {
      for (int x = 0; x < board.width; ++x) corners3d.emplace_back(float(x), float(y), 0.0f);
    }
    std::vector<std::vector<cv::Point3f>> object;
    std::vector<std::vector<cv::Point2f>> left, right;
    cv::Size size;
    for (const QString& pair : kDevelopment) {
      const cv::Mat l = cv::imread(image(QStringLiteral("left"), pair).toStdString(), 0);
      const cv::Mat r = cv::imread(image(QStringLiteral("right"), pair).toStdString(), 0);
      QVERIFY2(!l.empty() && !r.empty(), qPrintable(pair));
      size = l.size();
      std::vector<cv::Point2f> cl, cr;
      QVERIFY2(cv::findChessboardCorners(l, board, cl) && cv::findChessboardCorners(r, board, cr),
               qPrintable(pair));
      const cv::TermCriteria term(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01);
      cv::cornerSubPix(l, cl, {11, 11}, {-1, -1}, term);
      cv::cornerSubPix(r, cr, {11, 11}, {-1, -1}, term);
      object.push_back(corners3d);
      left.push_back(cl);
      right.push_back(cr);
    }
    cv::Mat K1, K2, R, T, E, F;
    const double rms1 =
        cv::calibrateCamera(object, left, size, K1, D1_, cv::noArray(), cv::noArray());
    const double rms2 =
        cv::calibrateCamera(object, right, size, K2, D2_, cv::noArray(), cv::noArray());
    const double rms = cv::stereoCalibrate(object, left, right, K1, D1_, K2, D2_, size, R, T, E, F,
                                           cv::CALIB_FIX_INTRINSIC);
    qInfo("stereo calibration of pairs 01-07: rms %.3f / %.3f / %.3f px", rms1, rms2, rms);
    QVERIFY(rms1 < 1.0 && rms2 < 1.0 && rms < 1.0);
    K1_ = cv::Matx33d(K1);
    K2_ = cv::Matx33d(K2);
    const cv::Matx33d Rm(R);
    const cv::Vec3d c = -(Rm.t() * cv::Vec3d(T));  // the right camera's centre, left camera frame
    truePhi_deg_ = std::atan2(c[0], c[2]) * kToDeg;
    trueYaw_deg_ = std::atan2(Rm(2, 0), Rm(2, 2)) * kToDeg;
    qInfo("ground truth: right camera %.2f squares away, phi %.2f deg, yaw %.2f deg", cv::norm(T),
          truePhi_deg_, trueYaw_deg_);
    QVERIFY(std::abs(truePhi_deg_ - 90.0) < 2.0 && std::abs(trueYaw_deg_) < 1.0);

    for (const auto& [name, K, D] : {std::tuple{QStringLiteral("left.yml"), K1_, D1_},
                                     std::tuple{QStringLiteral("right.yml"), K2_, D2_}}) {
      retrace::vision::CameraCalibration calibration;
      calibration.camera.width = size.width;
      calibration.camera.height = size.height;
      calibration.camera.fx_px = K(0, 0);
      calibration.camera.fy_px = K(1, 1);
      calibration.camera.cx_px = K(0, 2);
      calibration.camera.cy_px = K(1, 2);
      calibration.distortion.assign(D.ptr<double>(), D.ptr<double>() + D.total());
      QString error;
      QVERIFY2(retrace::vision::writeCameraFile(dir_.filePath(name), calibration, &error),
               qPrintable(error));
    }
  }

  void developmentPairsAreRightOrDeclaredUnreliable() { verifyPairs(kDevelopment); }

  void independentPairsMeetTheSameBar() {
    // Held out: nothing was tuned on these pairs (the ground truth still comes from 01…07).
    verifyPairs(kIndependent);
  }

  void aWrongCalibrationIsNeverConfidentlyWrong() {
    // The left camera's calibration for both images: the right camera's principal point is 11 px
    // lower, which no motion on a level floor explains.
    const QStringList camera{QStringLiteral("--camera"), dir_.filePath(QStringLiteral("left.yml"))};
    for (const QString& pair : kDevelopment) {
      const Answer a = match(pair, camera);
      qInfo("pair %s, left calibration for both: %s (%s) phi %.1f yaw %.1f", qPrintable(pair),
            qPrintable(a.geometry), qPrintable(a.model), a.phi_deg, a.yaw_deg);
      QVERIFY2(!a.geometry.isEmpty(), qPrintable(pair));
      if (!a.confident) continue;
      QVERIFY2(angleError(a.phi_deg, truePhi_deg_) <= 5.0, qPrintable(pair));
      QVERIFY2(angleError(a.yaw_deg, trueYaw_deg_) <= 3.0, qPrintable(pair));
    }
  }

  void aloePairWithANominalCamera() {
    // Middlebury's rectified aloe pair: the right view straight to the right (φ 90°, yaw 0°), no
    // calibration, so the fundamental matrix with a nominal camera.
    const auto r = runRetrace({QStringLiteral("match"), kData + QStringLiteral("aloeL.jpg"),
                               kData + QStringLiteral("aloeR.jpg"), QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    qInfo("aloe: %s (%s) phi %.1f yaw %.1f", qPrintable(o.value("geometry").toString()),
          qPrintable(o.value("model").toString()), o.value("phi_deg").toDouble(),
          o.value("yaw_deg").toDouble());
    QCOMPARE(o.value("geometry").toString(), QStringLiteral("valid"));
    QVERIFY(angleError(o.value("phi_deg").toDouble(), 90.0) <= 10.0);
    QVERIFY(std::abs(o.value("yaw_deg").toDouble()) <= 3.0);
  }

 private:
  /// Every confident answer within 5° in φ and 3° in yaw, at most one pair unreliable.
  void verifyPairs(const QStringList& pairs) {
    int unreliable = 0;
    for (const QString& pair : pairs) {
      const Answer ours = report(pair);
      if (!ours.confident) {
        ++unreliable;
        continue;
      }
      QVERIFY2(angleError(ours.phi_deg, truePhi_deg_) <= 5.0, qPrintable(pair));
      QVERIFY2(angleError(ours.yaw_deg, trueYaw_deg_) <= 3.0, qPrintable(pair));
    }
    QVERIFY2(unreliable <= 1, qPrintable(QString::number(unreliable)));
  }

  /// Runs ours (each camera's calibration) and OpenCV's default on a pair; prints the table row.
  Answer report(const QString& pair) {
    const Answer ours =
        match(pair, {QStringLiteral("--camera"), dir_.filePath(QStringLiteral("left.yml")),
                     QStringLiteral("--camera-b"), dir_.filePath(QStringLiteral("right.yml"))});
    const Answer cv = openCvDefault(pair, K1_, D1_, K2_, D2_);
    qInfo("| %s | %.1f / %.1f | %s | %.1f / %.1f | %s (%s) |", qPrintable(pair), truePhi_deg_,
          trueYaw_deg_,
          ours.confident ? qPrintable(QStringLiteral("%1 / %2")
                                          .arg(ours.phi_deg, 0, 'f', 1)
                                          .arg(ours.yaw_deg, 0, 'f', 1))
                         : "—",
          cv.phi_deg, cv.yaw_deg, qPrintable(ours.geometry), qPrintable(ours.model));
    return ours;
  }

  QTemporaryDir dir_;
  cv::Matx33d K1_, K2_;
  cv::Mat D1_, D2_;
  double truePhi_deg_ = 0.0;
  double trueYaw_deg_ = 0.0;
};

QTEST_GUILESS_MAIN(TestMatchRealPairs)
#include "tst_match_real_pairs.moc"
