// FailurePolicy <-> the JSON of edges.failure_policy.

#include <nlohmann/json.hpp>

#include "visnav/store/map_records.h"
#include "visnav/store/store_error.h"

namespace visnav::store {

std::string FailurePolicy::toJson() const {
  nlohmann::json j;
  switch (kind) {
    case Kind::Retry:
      j = {{"kind", "retry"}, {"n", retries}};
      break;
    case Kind::Wait:
      j = {{"kind", "wait"}, {"s", waitSeconds}};
      break;
    case Kind::Replan:
      j = {{"kind", "replan"}};
      break;
    case Kind::Abort:
      j = {{"kind", "abort"}};
      break;
  }
  return j.dump();
}

FailurePolicy FailurePolicy::fromJson(std::string_view json, std::string_view where) {
  const auto fail = [&](const std::string& why) {
    return StoreError("VisNav store: " + std::string(where) + ": failure_policy " +
                      std::string(json) + " " + why +
                      " (expected {\"kind\":\"retry\",\"n\":N}, {\"kind\":\"wait\",\"s\":S}, "
                      "{\"kind\":\"replan\"} or {\"kind\":\"abort\"})");
  };
  const auto j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("kind") || !j["kind"].is_string())
    throw fail("is not a JSON object with a \"kind\"");
  const auto kindText = j["kind"].get<std::string>();
  FailurePolicy p;
  if (kindText == "retry") {
    if (!j.contains("n") || !j["n"].is_number_integer() || j["n"].get<int>() < 0)
      throw fail("needs a count n >= 0");
    p.kind = Kind::Retry;
    p.retries = j["n"].get<int>();
  } else if (kindText == "wait") {
    if (!j.contains("s") || !j["s"].is_number() || j["s"].get<double>() < 0)
      throw fail("needs seconds s >= 0");
    p.kind = Kind::Wait;
    p.waitSeconds = j["s"].get<double>();
  } else if (kindText == "replan") {
    p.kind = Kind::Replan;
  } else if (kindText == "abort") {
    p.kind = Kind::Abort;
  } else {
    throw fail("has an unknown kind");
  }
  return p;
}

}  // namespace visnav::store
