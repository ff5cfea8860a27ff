// The coverage map of the calibration wizard: corners land in the right cells of the grid.
#include <QTest>

#include "core/calibration/CalibrationCoverage.h"

using retrace::calibration::CalibrationCoverage;

class TestCalibrationCoverage : public QObject {
  Q_OBJECT

 private slots:
  void cornersFallIntoTheirCells() {
    CalibrationCoverage coverage(cv::Size(640, 480), 8, 6);  // cells of 80×80 px
    QCOMPARE(coverage.coveredFraction(), 0.0);
    QCOMPARE(coverage.maxCount(), 0);
    coverage.addView(
        {{0.f, 0.f}, {79.9f, 79.9f}, {80.f, 0.f}, {639.9f, 479.9f}, {-1.f, 10.f}, {640.f, 10.f}});
    QCOMPARE(coverage.views(), 1);
    QCOMPARE(coverage.count(0, 0), 2);
    QCOMPARE(coverage.count(1, 0), 1);
    QCOMPARE(coverage.count(7, 5), 1);
    QCOMPARE(coverage.count(8, 0), 0);  // outside the grid
    QCOMPARE(coverage.maxCount(), 2);
    QCOMPARE(coverage.coveredFraction(), 3.0 / 48.0);
    coverage.clear();
    QCOMPARE(coverage.views(), 0);
    QCOMPARE(coverage.coveredFraction(), 0.0);
  }
};

QTEST_GUILESS_MAIN(TestCalibrationCoverage)
#include "tst_calibration_coverage.moc"
