// The kobuki driver against its firmware emulator over a pseudo-terminal.
#include "tests/hardware/SerialLinkChecks.h"

using namespace retrace::test;

class TestSerialKobuki : public QObject {
  Q_OBJECT

 private slots:
  void odometryMatchesTruth() { checkOdometryMatchesTruth("kobuki"); }
  void watchdogStopsWhenCommandsCease() { checkWatchdogStops("kobuki"); }
  void bumpStopsAndRaisesAFault() { checkBumpStops("kobuki"); }
  void unplugIsDetectedAndReconnectWaitsForTheOperator() { checkUnplugAndReconnect("kobuki"); }
  void garbageNeverCrashesNorMoves() { checkGarbage("kobuki"); }
  void emergencyStopGoesOutAtOnce() { checkEmergencyStop("kobuki"); }
  void lostLinkStopsBeforeClosing_data() { addLostLinkRows(); }
  void lostLinkStopsBeforeClosing() {
    QFETCH(int, fault);
    checkLostLinkStopsBeforeClosing("kobuki", EmulatorFault(fault));
  }
  void implausibleEncoderReadingsAreRejected() {
    checkImplausibleEncoderReadingsAreRejected("kobuki");
  }
};

QTEST_GUILESS_MAIN(TestSerialKobuki)
#include "tst_serial_kobuki.moc"
