# Devices with injectable faults (header-only): shared by tests/reliability and
# `visnav-cli bench faults` (docs/safety.md). Never linked into the app's device paths.
visnav_core_module(faults PUBLIC_DEPS visnav::hardware visnav::engine)
