#pragma once
// The QtTest class of test_rosbridge_protocol.cpp (declared here so moc never reads the test's JSON
// text).
#include <QObject>
#include <QTemporaryDir>

class TestRosbridgeProtocol : public QObject {
  Q_OBJECT
 private slots:
  void operationsAreRosbridgeV2Json();
  void twistStampedForMoveItServo();
  void odometryToThesisAxes();
  void badOdometryNamesTopicAndField();
  void envelopeErrors();
  void compressedImageDecodes();
  void rawImageRgbToBgr();
  void jointStatePicksNamedJoints();
  void base64RoundTrip();
  void inboxStampsFromHeaders();
  void inboxRefusesWrongFramesAndImages();
  void inboxCropsOmniFramesAroundTheMirrorCentre();
  void settingsRefusedNamingTheField();
  void shippedProfileIsValid();
};
