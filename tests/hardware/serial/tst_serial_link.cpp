// Each serial driver against its firmware emulator over a pseudo-terminal: every check runs once
// per dialect that has what it checks (a data row each), with the checks shared in
// SerialLinkChecks.h. The bump check has no Arduino row: ros_arduino_bridge reports no bumper.
#include <initializer_list>

#include "tests/hardware/serial/SerialLinkChecks.h"

using namespace retrace::test;

namespace {

/// One row per dialect.
void addProtocolRows(std::initializer_list<const char*> protocols) {
  QTest::addColumn<QString>("protocol");
  for (const char* protocol : protocols) QTest::newRow(protocol) << QString::fromLatin1(protocol);
}

void addEveryProtocol() { addProtocolRows({"create2", "kobuki", "arduino"}); }

}  // namespace

class TestSerialLink : public QObject {
  Q_OBJECT

 private slots:
  void odometryMatchesTruth_data() { addEveryProtocol(); }
  void odometryMatchesTruth() { checkOdometryMatchesTruth(protocol()); }
  void watchdogStopsWhenCommandsCease_data() { addEveryProtocol(); }
  void watchdogStopsWhenCommandsCease() { checkWatchdogStops(protocol()); }
  void bumpStopsAndRaisesAFault_data() { addProtocolRows({"create2", "kobuki"}); }
  void bumpStopsAndRaisesAFault() { checkBumpStops(protocol()); }
  void unplugIsDetectedAndReconnectWaitsForTheOperator_data() { addEveryProtocol(); }
  void unplugIsDetectedAndReconnectWaitsForTheOperator() { checkUnplugAndReconnect(protocol()); }
  void garbageNeverCrashesNorMoves_data() { addEveryProtocol(); }
  void garbageNeverCrashesNorMoves() { checkGarbage(protocol()); }
  void emergencyStopGoesOutAtOnce_data() { addEveryProtocol(); }
  void emergencyStopGoesOutAtOnce() { checkEmergencyStop(protocol()); }
  void lostLinkStopsBeforeClosing_data() {
    // Every dialect crossed with every way a link looks lost.
    QTest::addColumn<QString>("protocol");
    QTest::addColumn<int>("fault");
    for (const char* protocol : {"create2", "kobuki", "arduino"}) {
      for (const auto& [name, fault] : lostLinkFaults()) {
        QTest::addRow("%s %s", protocol, name) << QString::fromLatin1(protocol) << int(fault);
      }
    }
  }
  void lostLinkStopsBeforeClosing() {
    QFETCH(int, fault);
    checkLostLinkStopsBeforeClosing(protocol(), EmulatorFault(fault));
  }
  void implausibleEncoderReadingsAreRejected_data() { addEveryProtocol(); }
  void implausibleEncoderReadingsAreRejected() {
    checkImplausibleEncoderReadingsAreRejected(protocol());
  }

 private:
  /// The dialect of the row that runs.
  static QString protocol() {
    QFETCH(QString, protocol);
    return protocol;
  }
};

QTEST_GUILESS_MAIN(TestSerialLink)
#include "tst_serial_link.moc"
