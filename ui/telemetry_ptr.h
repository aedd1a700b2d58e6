#pragma once
// The engine's immutable telemetry snapshot as the UI passes it around (signals, slots).

#include <QMetaType>
#include <memory>

#include "visnav/engine/telemetry.h"

namespace visnav::ui {

using TelemetryPtr = std::shared_ptr<const engine::Telemetry>;

}  // namespace visnav::ui

Q_DECLARE_METATYPE(visnav::ui::TelemetryPtr)
Q_DECLARE_METATYPE(visnav::geometry::Twist2D)
