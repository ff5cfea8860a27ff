// `retrace match A B`: what the homing core sees between two images, for a user debugging them.
#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <utility>

#include "app/Command.h"
#include "core/vision/CameraFile.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/FeatureMatcher.h"
#include "core/vision/ImageFile.h"
#include "core/vision/MatchDrawing.h"
#include "core/vision/MotionEstimator.h"
#include "core/vision/PaperCamera.h"

namespace retrace::app {

namespace {

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(MatchCommand)
};

QString number(double value, int decimals = 2) { return QString::number(value, 'f', decimals); }

std::vector<cv::Point2f> positions(const vision::FeatureSet& features) {
  std::vector<cv::Point2f> points;
  cv::KeyPoint::convert(features.keypoints, points);
  return points;
}

void moveKeypoints(vision::FeatureSet& features, const std::vector<cv::Point2f>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) features.keypoints[i].pt = points[i];
}

}  // namespace

class MatchCommand : public Command {
 public:
  QString name() const override { return QStringLiteral("match"); }

  QString summary() const override {
    return Tr::tr("Match two images: matches, inliers, direction φ, yaw, mean |Δu| and |Δv|.");
  }

  void addOptions(QCommandLineParser& parser) const override {
    parser.addPositionalArgument(QStringLiteral("A"),
                                 Tr::tr("The current view (camera 1), an image file."));
    parser.addPositionalArgument(
        QStringLiteral("B"),
        Tr::tr(
            "The reference view (camera 2), the same size. φ > 0: B was taken to the right of A."));
    parser.addOption({QStringLiteral("camera"),
                      Tr::tr("OpenCV calibration file (camera_matrix, distortion_coefficients, "
                             "image_width, image_height). Without it a nominal camera is assumed: "
                             "62.2° horizontal field of view, square pixels, centred."),
                      Tr::tr("file")});
    parser.addOption(
        {QStringLiteral("camera-b"),
         Tr::tr("Calibration file of the camera that took B, when another camera than A's (the "
                "second camera of a stereo pair). Needs --camera; A's mount applies to both."),
         Tr::tr("file")});
    parser.addOption(
        {QStringLiteral("general"),
         Tr::tr("With --camera: fit a general essential matrix (five degrees of freedom, tested "
                "for a planar scene) instead of a motion on a level floor (two), for a handheld "
                "camera or one that also pitches or rolls between the views.")});
    parser.addOption(
        {QStringLiteral("unguided"),
         Tr::tr("With --camera: keep the first matches (image-wide ratio test) instead of "
                "matching again among the pairs the estimated motion explains.")});
    parser.addOption({QStringLiteral("features"),
                      Tr::tr("Feature type: sift (default), orb or akaze."), Tr::tr("type"),
                      QStringLiteral("sift")});
    parser.addOption(
        {QStringLiteral("out"),
         Tr::tr("Write both images side by side with the matches drawn (inliers green, "
                "outliers red) to this PNG file."),
         Tr::tr("file")});
    parser.addOption({QStringLiteral("json"), Tr::tr("Print a JSON object instead of text.")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    const QStringList files = parser.positionalArguments();
    if (files.size() != 2) {
      return console.fail(kExitUsage,
                          Tr::tr("expects two image files, A and B (got %1)").arg(files.size()));
    }
    const QString featureName = parser.value(QStringLiteral("features"));
    const auto type = vision::parseFeatureType(featureName);
    if (!type) {
      return console.fail(kExitUsage,
                          Tr::tr("--features: unknown feature type '%1' (use sift, orb or akaze)")
                              .arg(featureName));
    }

    QString error;
    const cv::Mat a = vision::readImage(files[0], &error);
    if (a.empty()) return console.fail(kExitUsage, error);
    const cv::Mat b = vision::readImage(files[1], &error);
    if (b.empty()) return console.fail(kExitUsage, error);
    if (a.size() != b.size()) {
      return console.fail(kExitUsage,
                          Tr::tr("%1 is %2×%3 but %4 is %5×%6: the two images must have "
                                 "the same size")
                              .arg(files[0])
                              .arg(a.cols)
                              .arg(a.rows)
                              .arg(files[1])
                              .arg(b.cols)
                              .arg(b.rows));
    }

    std::optional<vision::CameraCalibration> calibration, calibrationB;
    const QString cameraFile = parser.value(QStringLiteral("camera"));
    if (parser.isSet(QStringLiteral("camera-b")) && !parser.isSet(QStringLiteral("camera"))) {
      return console.fail(kExitUsage, Tr::tr("--camera-b needs --camera (the calibration of A)"));
    }
    for (const char* option : {"camera", "camera-b"}) {
      const QString name = QLatin1String(option);
      if (!parser.isSet(name)) continue;
      const QString file = parser.value(name);
      auto& target = name == QLatin1String("camera") ? calibration : calibrationB;
      target = vision::readCameraFile(file, &error);
      if (!target) return console.fail(kExitUsage, Tr::tr("--%1: %2").arg(name, error));
      const CameraModel& c = target->camera;
      if (c.width != a.cols || c.height != a.rows) {
        return console.fail(kExitUsage, Tr::tr("--%1: %2 is calibrated for %3×%4 images but the "
                                               "images are %5×%6")
                                            .arg(name, file)
                                            .arg(c.width)
                                            .arg(c.height)
                                            .arg(a.cols)
                                            .arg(a.rows));
      }
    }

    vision::FeatureExtractorParams extractorParams;
    extractorParams.type = *type;
    vision::FeatureExtractor extractor(extractorParams);
    const vision::FeatureSet fa = extractor.extract(a);
    const vision::FeatureSet fb = extractor.extract(b);
    vision::FeatureMatcher matcher;
    vision::MotionParams params;
    const CameraModel nominal = vision::nominalCamera(a.cols, a.rows);
    params.nominalCamera = nominal;
    params.planar = !parser.isSet(QStringLiteral("general"));
    params.guidedMatching = !parser.isSet(QStringLiteral("unguided"));
    std::vector<cv::Point2f> pa, pb;  // the matched pixels of A and B
    vision::MotionResult result;
    if (calibration) {
      CameraModel camera = calibration->camera;
      if (calibrationB || calibration->needsFullDistortion()) {
        // CameraModel carries the first five coefficients only, and one camera: remove the whole
        // lens models from the keypoints here, and see B's through A's intrinsics.
        vision::FeatureSet ua = fa, ub = fb;
        moveKeypoints(ua, vision::undistortPixels(positions(fa), *calibration));
        moveKeypoints(ub, vision::undistortPixels(
                              positions(fb), calibrationB ? *calibrationB : *calibration, &camera));
        camera.k1 = camera.k2 = camera.p1 = camera.p2 = camera.k3 = 0.0;
        result = vision::matchAndEstimate(ua, ub, &camera, matcher, params, pa, pb);
        vision::matchedPoints(fa, fb, result.matches, pa, pb);
      } else {
        result = vision::matchAndEstimate(fa, fb, &camera, matcher, params, pa, pb);
      }
    } else {
      result = vision::matchAndEstimate(fa, fb, nullptr, matcher, params, pa, pb);
    }
    const vision::MotionEstimate& e = result.estimate;

    const QString outFile = parser.value(QStringLiteral("out"));
    if (parser.isSet(QStringLiteral("out"))) {
      const cv::Mat picture = vision::drawMatchPicture(a, b, pa, pb, result.inlierMask);
      if (!vision::writePng(outFile, picture, &error)) {
        return console.fail(kExitUsage, Tr::tr("--out: %1").arg(error));
      }
    }

    const bool phiKnown = e.geometryValid && !result.phiUnknown();
    // A short baseline still measures the rotation; an off-floor or ambiguous planar fit not.
    const bool yawKnown = e.geometryValid && (phiKnown || result.shortBaseline());
    QJsonObject support;
    const std::pair<const char*, int> supports[] = {{"planar", result.planarInliers},
                                                    {"essential", result.generalInliers},
                                                    {"homography", result.homographyInliers},
                                                    {"floor_alias", result.floorAliasInliers}};
    for (const auto& [model, inliers] : supports) {
      if (inliers >= 0) support[QLatin1String(model)] = inliers;
    }
    if (parser.isSet(QStringLiteral("json"))) {
      QJsonObject o;
      o[QStringLiteral("matches")] = e.matches;
      o[QStringLiteral("inliers")] = e.inliers;
      o[QStringLiteral("phi_deg")] = phiKnown ? QJsonValue(e.phi_deg) : QJsonValue();
      o[QStringLiteral("yaw_deg")] = yawKnown ? QJsonValue(e.yaw_deg) : QJsonValue();
      o[QStringLiteral("mean_du_px")] = e.mean_du_px;
      o[QStringLiteral("mean_dv_px")] = e.mean_dv_px;
      o[QStringLiteral("mean_duv_px")] = e.mean_duv_px;
      o[QStringLiteral("calibrated")] = e.calibrated;
      o[QStringLiteral("nominal_camera")] = !calibration.has_value();
      o[QStringLiteral("geometry")] = QLatin1String(vision::problemKey(result.problem));
      o[QStringLiteral("model")] = QLatin1String(vision::motionModelName(result.model));
      o[QStringLiteral("support")] = support;
      o[QStringLiteral("phi_uncertainty_deg")] =
          result.phiUncertainty_deg >= 0.0 && std::isfinite(result.phiUncertainty_deg)
              ? QJsonValue(result.phiUncertainty_deg)
              : QJsonValue();
      console.out() << QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented));
    } else {
      QTextStream& out = console.out();
      const QString unknown = Tr::tr("unknown");
      out << "features: " << vision::featureTypeName(*type) << '\n';
      out << "keypoints_a: " << fa.keypoints.size() << '\n';
      out << "keypoints_b: " << fb.keypoints.size() << '\n';
      out << "matches: " << e.matches << '\n';
      out << "inliers: " << e.inliers << '\n';
      out << "phi_deg: " << (phiKnown ? number(e.phi_deg) : unknown) << '\n';
      out << "yaw_deg: " << (yawKnown ? number(e.yaw_deg) : unknown) << '\n';
      out << "mean_du_px: " << number(e.mean_du_px) << '\n';
      out << "mean_dv_px: " << number(e.mean_dv_px) << '\n';
      out << "mean_duv_px: " << number(e.mean_duv_px) << '\n';
      out << "calibrated: " << (e.calibrated ? "true" : "false") << '\n';
      out << "nominal_camera: " << (calibration ? "false" : "true") << '\n';
      if (calibration) {
        const CameraModel& c = calibration->camera;
        out << "camera: "
            << Tr::tr("%1 (fx %2 px, fy %3 px, cx %4 px, cy %5 px)")
                   .arg(cameraFile, number(c.fx_px, 1), number(c.fy_px, 1), number(c.cx_px, 1),
                        number(c.cy_px, 1))
            << '\n';
      } else {
        out << "camera: "
            << Tr::tr(
                   "nominal, assumed because no --camera was given: %1° horizontal field of view "
                   "across %2 px (fx = fy = %3 px, centred); φ and yaw are approximate")
                   .arg(number(vision::kPaperHfov_deg, 1))
                   .arg(a.cols)
                   .arg(number(nominal.fx_px, 1))
            << '\n';
      }
      out << "geometry: "
          << (result.problem == vision::MotionProblem::None
                  ? Tr::tr("valid")
                  : vision::describeProblem(result.problem))
          << '\n';
      out << "model: " << vision::motionModelName(result.model) << '\n';
      if (!support.isEmpty()) {
        QStringList parts;
        for (auto it = support.begin(); it != support.end(); ++it) {
          parts << QStringLiteral("%1 %2").arg(it.key()).arg(it.value().toInt());
        }
        out << "support: " << parts.join(QStringLiteral(", ")) << '\n';
      }
      if (parser.isSet(QStringLiteral("out"))) out << "picture: " << outFile << '\n';
    }
    console.out().flush();
    return e.geometryValid ? kExitSuccess : kExitTaskFailed;
  }
};

RETRACE_REGISTER_COMMAND(MatchCommand)

}  // namespace retrace::app
