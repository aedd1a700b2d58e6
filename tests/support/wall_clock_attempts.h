#pragma once
// A wall-clock measurement on a shared machine: one stall of the machine (the host, another
// guest) is not the code's. A bound that must hold is measured up to `attempts` times and holds
// when one attempt meets it; every failed attempt is printed. A regression fails every attempt.
#include <QString>
#include <QtGlobal>

namespace visnav::testing {

/// `measure` runs one attempt and returns why it missed the bound, or an empty string.
/// Returns the last attempt's miss, empty when one attempt held.
template <class Measure>
QString holdsInOneOf(int attempts, Measure measure) {
  QString miss;
  for (int i = 1; i <= attempts; ++i) {
    miss = measure();
    if (miss.isEmpty()) return miss;
    qInfo("attempt %d of %d missed: %s", i, attempts, qPrintable(miss));
  }
  return miss;
}

}  // namespace visnav::testing
