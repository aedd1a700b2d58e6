#include "visnav/engine/device_set.h"

namespace visnav::engine {

DeviceSet DeviceSet::fromProvider(hardware::ProviderHandle provider) {
  DeviceSet set;
  if (!provider) return set;
  set.base = provider->mobileBase();
  set.panTilt = provider->panTilt();
  set.cameras = provider->cameras();
  set.simulation = provider->simulation();
  set.provider = std::move(provider);
  return set;
}

}  // namespace visnav::engine
