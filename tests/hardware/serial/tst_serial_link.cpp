// Each serial driver against its firmware emulator over a pseudo-terminal: every check runs once
// per dialect (the global data rows), with the checks shared in SerialLinkChecks.h.
#include "tests/hardware/serial/SerialLinkChecks.h"

using namespace retrace::test;

class TestSerialLink : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase_data() {
    QTest::addColumn<QString>("protocol");
    for (const char* protocol : {"create2", "kobuki", "arduino"})
      QTest::newRow(protocol) << QString::fromLatin1(protocol);
  }

  void odometryMatchesTruth() { checkOdometryMatchesTruth(protocol()); }
  void watchdogStopsWhenCommandsCease() { checkWatchdogStops(protocol()); }
  void bumpStopsAndRaisesAFault() {
    if (protocol() == QLatin1String("arduino")) QSKIP("ros_arduino_bridge reports no bumper");
    checkBumpStops(protocol());
  }
  void unplugIsDetectedAndReconnectWaitsForTheOperator() { checkUnplugAndReconnect(protocol()); }
  void garbageNeverCrashesNorMoves() { checkGarbage(protocol()); }
  void emergencyStopGoesOutAtOnce() { checkEmergencyStop(protocol()); }
  void lostLinkStopsBeforeClosing_data() { addLostLinkRows(); }
  void lostLinkStopsBeforeClosing() {
    QFETCH(int, fault);
    checkLostLinkStopsBeforeClosing(protocol(), EmulatorFault(fault));
  }
  void implausibleEncoderReadingsAreRejected() {
    checkImplausibleEncoderReadingsAreRejected(protocol());
  }

 private:
  /// The dialect of the global row that runs.
  static QString protocol() {
    QFETCH_GLOBAL(QString, protocol);
    return protocol;
  }
};

QTEST_GUILESS_MAIN(TestSerialLink)
#include "tst_serial_link.moc"
