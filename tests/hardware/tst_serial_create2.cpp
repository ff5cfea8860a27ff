// The create2 driver against its firmware emulator over a pseudo-terminal.
#include "tests/hardware/SerialLinkChecks.h"

using namespace retrace::test;

class TestSerialCreate2 : public QObject {
  Q_OBJECT

 private slots:
  void odometryMatchesTruth() { checkOdometryMatchesTruth("create2"); }
  void watchdogStopsWhenCommandsCease() { checkWatchdogStops("create2"); }
  void bumpStopsAndRaisesAFault() { checkBumpStops("create2"); }
  void unplugIsDetectedAndReconnectWaitsForTheOperator() { checkUnplugAndReconnect("create2"); }
  void garbageNeverCrashesNorMoves() { checkGarbage("create2"); }
  void emergencyStopGoesOutAtOnce() { checkEmergencyStop("create2"); }
  void lostLinkStopsBeforeClosing_data() { addLostLinkRows(); }
  void lostLinkStopsBeforeClosing() {
    QFETCH(int, fault);
    checkLostLinkStopsBeforeClosing("create2", EmulatorFault(fault));
  }
  void implausibleEncoderReadingsAreRejected() {
    checkImplausibleEncoderReadingsAreRejected("create2");
  }
};

QTEST_GUILESS_MAIN(TestSerialCreate2)
#include "tst_serial_create2.moc"
