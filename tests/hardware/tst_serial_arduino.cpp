// The arduino driver against its firmware emulator over a pseudo-terminal.
#include "tests/hardware/SerialLinkChecks.h"

using namespace retrace::test;

class TestSerialArduino : public QObject {
  Q_OBJECT

 private slots:
  void odometryMatchesTruth() { checkOdometryMatchesTruth("arduino"); }
  void watchdogStopsWhenCommandsCease() { checkWatchdogStops("arduino"); }
  void unplugIsDetectedAndReconnectWaitsForTheOperator() { checkUnplugAndReconnect("arduino"); }
  void garbageNeverCrashesNorMoves() { checkGarbage("arduino"); }
  void emergencyStopGoesOutAtOnce() { checkEmergencyStop("arduino"); }
  void lostLinkStopsBeforeClosing_data() { addLostLinkRows(); }
  void lostLinkStopsBeforeClosing() {
    QFETCH(int, fault);
    checkLostLinkStopsBeforeClosing("arduino", EmulatorFault(fault));
  }
  void implausibleEncoderReadingsAreRejected() {
    checkImplausibleEncoderReadingsAreRejected("arduino");
  }
};

QTEST_GUILESS_MAIN(TestSerialArduino)
#include "tst_serial_arduino.moc"
