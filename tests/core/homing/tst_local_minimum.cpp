// The arrival detector: a local minimum below the threshold, confirmed by a sustained rise.
#include <QTest>
#include <cmath>
#include <random>

#include "core/homing/LocalMinimumDetector.h"

using retrace::homing::LocalMinimumDetector;

class TestLocalMinimum : public QObject {
  Q_OBJECT

 private:
  /// Index at which the detector fires on `values`, or -1.
  static int firesAt(const std::vector<double>& values, LocalMinimumDetector::Settings s = {}) {
    LocalMinimumDetector detector(s);
    for (size_t i = 0; i < values.size(); ++i) {
      if (detector.add(values[i])) return int(i);
    }
    return -1;
  }

 private slots:
  void firesShortlyAfterTheMinimumOfANoisyV() {
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.05);
    std::vector<double> values;
    for (int i = 0; i < 100; ++i) values.push_back(std::abs(10.0 - 0.2 * i) + noise(rng));
    const int at = firesAt(values);
    QVERIFY2(at > 50 && at <= 58, qPrintable(QString::number(at)));  // minimum at i = 50
  }

  void ignoresASingleNoisyDip() {
    // Still approaching (values falling towards 2 px) with one outlier frame near zero.
    std::vector<double> values;
    for (int i = 0; i < 40; ++i) values.push_back(12.0 - 0.25 * i);
    values[20] = 0.1;
    QCOMPARE(firesAt(values), -1);
  }

  void ignoresAMinimumAboveTheThreshold() {
    std::vector<double> values;
    for (int i = 0; i < 60; ++i) values.push_back(6.0 + std::abs(30 - i) * 0.2);
    QCOMPARE(firesAt(values), -1);
  }

  void plateauDoesNotFire() {
    std::vector<double> values(50, 1.0);
    QCOMPARE(firesAt(values), -1);
  }

  void aShortBumpBeforeTheRealMinimumDoesNotFire() {
    // Falls to 3 px, rises for two frames only (a person crossing), then falls on to 0.5 px.
    std::vector<double> values{8, 7, 6, 5, 4, 3, 3.8, 3.9, 2.5, 2, 1.5, 1, 0.5, 0.6};
    QCOMPARE(firesAt(values), -1);
    values.insert(values.end(), {1.2, 1.6, 2.0, 2.4});
    QCOMPARE(firesAt(values), int(values.size()) - 1);
  }

  void resetForgetsTheMinimum() {
    LocalMinimumDetector detector({});
    for (double v : {3.0, 2.0, 1.0}) detector.add(v);
    QCOMPARE(detector.minimum(), 2.0);  // median of the window
    detector.reset();
    QVERIFY(std::isinf(detector.minimum()));
  }
};

QTEST_GUILESS_MAIN(TestLocalMinimum)
#include "tst_local_minimum.moc"
