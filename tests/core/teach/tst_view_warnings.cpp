// Issue 17's teaching warnings: a waypoint whose view has too few features, or looks like a
// distant waypoint's, is flagged with what to do — by the rules alone, and by a TeachSession at
// the capture (as in the window and with the scripted operator).
#include <QTest>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/teach/TeachSession.h"
#include "core/teach/ViewWarnings.h"

using namespace retrace;
using teach::ViewWarning;

namespace {
route::Route routeAt(const std::vector<double>& z_m) {
  route::Route r;
  for (double z : z_m) {
    route::Waypoint w;
    w.odometry = {0.0, z, 0.0};
    r.waypoints.push_back(w);
  }
  return r;
}

cv::Mat photo(const char* name) {
  cv::Mat image = cv::imread(std::string("/usr/share/doc/opencv-doc/examples/data/") + name,
                             cv::IMREAD_GRAYSCALE);
  if (image.empty()) return image;
  cv::resize(image, image, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  return image;
}
}  // namespace

class TestViewWarnings : public QObject {
  Q_OBJECT

 private slots:
  void fewFeaturesAreFlaggedWithWhatToDo() {
    const route::Route r = routeAt({0.0, 1.0});
    const auto warnings = teach::viewWarnings(
        r, 1, [](int k) { return k == 1 ? 12 : 300; },
        [](int, int) { return teach::ViewComparison{}; });
    QCOMPARE(int(warnings.size()), 1);
    QCOMPARE(warnings[0].kind, ViewWarning::Kind::FewFeatures);
    QCOMPARE(warnings[0].features, 12);
    const QString text = teach::viewWarningText(warnings[0]);
    QVERIFY2(text.contains("Waypoint 2") && text.contains("12 features") &&
                 text.contains("Stop earlier") && text.contains("add a waypoint"),
             qPrintable(text));
    // At the threshold: nothing.
    QVERIFY(teach::viewWarnings(
                r, 1, [](int) { return 40; }, [](int, int) { return teach::ViewComparison{}; })
                .empty());
  }

  void aViewLikeADistantOneIsFlaggedNotItsNeighbours() {
    // Waypoints at 0, 1, 3 and 6 m; waypoint 3 (at 6 m) shares 150 matches, at the same place
    // in both images, with every other.
    const route::Route r = routeAt({0.0, 1.0, 3.0, 6.0});
    std::vector<std::pair<int, int>> asked;
    const auto warnings = teach::viewWarnings(
        r, 3, [](int) { return 200; },
        [&](int k, int i) {
          asked.emplace_back(k, i);
          return teach::ViewComparison{k == 1 ? 160 : 150, 1.0};
        });
    // Only pairs at least 2 m apart are compared: 0-3, 1-3 and 2-3 are 6, 5 and 3 m apart.
    QCOMPARE(int(asked.size()), 3);
    QCOMPARE(int(warnings.size()), 1);
    QCOMPARE(warnings[0].kind, ViewWarning::Kind::LooksLike);
    QCOMPARE(warnings[0].other, 1);  // the one it looks most like
    QCOMPARE(warnings[0].matches, 160);
    const QString text = teach::viewWarningText(warnings[0]);
    QVERIFY2(text.contains("Waypoint 4 looks like waypoint 2") && text.contains("add a waypoint"),
             qPrintable(text));
    // Half the fewer features is the bar: 99 of 200 is not alike.
    QVERIFY(teach::viewWarnings(
                r, 3, [](int) { return 200; },
                [](int, int) {
                  return teach::ViewComparison{99, 1.0};
                })
                .empty());
    // Features that moved (the same far wall seen from further back) are not alike.
    QVERIFY(teach::viewWarnings(
                r, 3, [](int) { return 200; },
                [](int, int) {
                  return teach::ViewComparison{200, 4.0};
                })
                .empty());
    // Neighbours closer than 2 m are never compared.
    const route::Route close = routeAt({0.0, 1.5});
    QVERIFY(teach::viewWarnings(
                close, 1, [](int) { return 200; },
                [](int, int) {
                  return teach::ViewComparison{200, 0.0};
                })
                .empty());
  }

  void aTeachSessionFlagsTheCaptureAtOnce() {
    const cv::Mat rich = photo("graf1.png");
    QVERIFY2(!rich.empty(), "opencv-doc's graf1.png (scripts/install-deps.sh installs it)");
    const cv::Mat blank(240, 320, CV_8UC1, cv::Scalar(128));
    teach::TeachSession session(CameraModel::fromFov(320, 240, 62.2, 46.4), {},
                                QStringLiteral("r"));
    session.onFrame(rich, 0.0, teach::TeachMotion::Halted, {0.0, 0.0, 0.0});
    teach::TeachEvent e = session.markStop(rich, 1.0, {0.0, 0.5, 0.0});
    QCOMPARE(e.waypoint, 0);
    QVERIFY(e.warnings.empty());
    // The same view 3 m on: it looks like waypoint 1.
    e = session.markStop(rich, 2.0, {0.0, 3.5, 0.0});
    QCOMPARE(e.waypoint, 1);
    QCOMPARE(int(e.warnings.size()), 1);
    QCOMPARE(e.warnings[0].kind, ViewWarning::Kind::LooksLike);
    QCOMPARE(e.warnings[0].other, 0);
    // A blank wall: too few features.
    e = session.finish(blank, 3.0, {0.0, 4.5, 0.0});
    QCOMPARE(e.waypoint, 2);
    QCOMPARE(int(e.warnings.size()), 1);
    QCOMPARE(e.warnings[0].kind, ViewWarning::Kind::FewFeatures);
    QCOMPARE(e.warnings[0].features, 0);
    QCOMPARE(int(session.warnings().size()), 2);
  }
};

QTEST_GUILESS_MAIN(TestViewWarnings)
#include "tst_view_warnings.moc"
