#pragma once
// The JSON of the manifest and of the index lines (docs/recording.md), shared by the Recorder
// and the loader so both sides read and write the same fields. Doubles are written by
// nlohmann-json in their shortest round-trip form, so replay gets the recorded values exactly.

#include <nlohmann/json.hpp>
#include <string>

#include "visnav/recording/recording_types.h"

namespace visnav::recording::format {

nlohmann::json toJson(const RecordingManifest& m);
/// Throws RecordingError "<origin>: <field>: ..." for a missing or mistyped field.
RecordingManifest manifestFromJson(const nlohmann::json& j, const std::string& origin);

nlohmann::json toJson(const OdometrySample& s);
nlohmann::json toJson(const PanTiltSample& s);
nlohmann::json toJson(const TwistCommand& s);
nlohmann::json toJson(const RatesCommand& s);
nlohmann::json toJson(const TelemetryLine& s);

/// Field readers for one index line: throw RecordingError "<origin>: field \"name\" ...".
double number(const nlohmann::json& j, const char* name, const std::string& origin);
std::int64_t integer(const nlohmann::json& j, const char* name, const std::string& origin);
std::string text(const nlohmann::json& j, const char* name, const std::string& origin);
bool flag(const nlohmann::json& j, const char* name, const std::string& origin);
/// A time in ns, within +-2^62.
hardware::Time time(const nlohmann::json& j, const char* name, const std::string& origin);

OdometrySample odometryFromJson(const nlohmann::json& j, const std::string& origin);
PanTiltSample panTiltFromJson(const nlohmann::json& j, const std::string& origin);
TwistCommand twistFromJson(const nlohmann::json& j, const std::string& origin);
RatesCommand ratesFromJson(const nlohmann::json& j, const std::string& origin);
TelemetryLine telemetryFromJson(const nlohmann::json& j, const std::string& origin);

}  // namespace visnav::recording::format
