#pragma once
// Object reference views in the map database (docs/store.md, object_sets + views + features):
// a taught reference view and its auxiliary views become one object reference-view set. The
// reference is the set's first view; each auxiliary view stores its orbit about the reference
// (about the camera's y, then x) in the view's pan and tilt fields, radians (a free-flying
// camera has no pan-tilt unit). Images PNG, features via store::toFeatureBlob.

#include <cstdint>
#include <string>

#include "servo_loop.h"

namespace visnav::store {
class Database;
}

namespace visnav::ui {

/// Writes the set and its views in one transaction (all or nothing); returns the object set id.
/// mapId 0: not tied to a map. Throws store::StoreError / std::invalid_argument (empty name, no
/// views).
std::int64_t storeObjectReference(store::Database& db, const std::string& name,
                                  const ReferenceCapture& capture, std::int64_t mapId = 0);

/// The stored views back as a capture (images decoded, features unpacked), the reference first.
/// The pose is not stored (it is the simulator's ground truth, never the map's): `sMc` stays
/// identity and a simulating caller sets it. Throws store errors naming the view.
ReferenceCapture loadObjectReference(const store::Database& db, std::int64_t objectSetId);

}  // namespace visnav::ui
