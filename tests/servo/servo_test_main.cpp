// One executable, several QtTest classes (one per file): moments, sensitivity, closed loop, virtual
// plane.
#include <QtTest>
#include <memory>

QObject* makeMomentTests();
QObject* makeSensitivityTests();
QObject* makeClosedLoopTests();
QObject* makeVirtualPlaneTests();
QObject* makeArmTests();

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  int rc = 0;
  for (auto make : {makeMomentTests, makeSensitivityTests, makeClosedLoopTests,
                    makeVirtualPlaneTests, makeArmTests}) {
    std::unique_ptr<QObject> t(make());
    rc |= QTest::qExec(t.get(), argc, argv);
  }
  return rc;
}
