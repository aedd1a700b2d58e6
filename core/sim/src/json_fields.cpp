#include "json_fields.h"

#include <cmath>
#include <sstream>

#include "visnav/sim/world_loader.h"

namespace visnav::sim::json_fields {

namespace {

std::string shortText(const Json& j) {
  std::string s = j.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

std::string got(const Json& j) {
  return ", got " + std::string(j.type_name()) + " " + shortText(j);
}

std::string numberText(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

void Value::fail(const std::string& what) const {
  throw WorldError(file_, path_, what);
}

double Value::number() const {
  if (!json_.is_number()) fail("expected a number" + got(json_));
  const double x = json_.get<double>();
  if (!std::isfinite(x)) fail("expected a finite number, got " + numberText(x));
  return x;
}

int Value::integer(int lo, int hi) const {
  if (!json_.is_number_integer()) fail("expected an integer" + got(json_));
  long long v = 0;  // 64-bit, so that huge values cannot wrap into range
  if (json_.is_number_unsigned()) {
    const auto u = json_.get<unsigned long long>();
    v = u > static_cast<unsigned long long>(hi) ? static_cast<long long>(hi) + 1
                                                : static_cast<long long>(u);
  } else {
    v = json_.get<long long>();
  }
  if (v < lo || v > hi)
    fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
         shortText(json_));
  return static_cast<int>(v);
}

bool Value::boolean() const {
  if (!json_.is_boolean()) fail("expected true or false" + got(json_));
  return json_.get<bool>();
}

std::string Value::string() const {
  if (!json_.is_string()) fail("expected a string" + got(json_));
  return json_.get<std::string>();
}

std::vector<Value> Value::array() const {
  if (!json_.is_array()) fail("expected an array" + got(json_));
  std::vector<Value> out;
  for (std::size_t i = 0; i < json_.size(); ++i)
    out.emplace_back(json_[i], indexed(path_, i), file_);
  return out;
}

Eigen::Vector2d Value::vec2() const {
  if (!json_.is_array() || json_.size() != 2) fail("expected an array of two numbers" + got(json_));
  return {Value(json_[0], indexed(path_, 0), file_).number(),
          Value(json_[1], indexed(path_, 1), file_).number()};
}

Eigen::Vector3d Value::vec3() const {
  if (!json_.is_array() || json_.size() != 3)
    fail("expected an array of three numbers" + got(json_));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = Value(json_[i], indexed(path_, i), file_).number();
  return v;
}

Eigen::Vector3f Value::colour() const {
  if (!json_.is_array() || json_.size() != 3)
    fail("expected a colour [r, g, b] with components in 0..1" + got(json_));
  const Eigen::Vector3d c = vec3();
  for (int i = 0; i < 3; ++i)
    if (c[i] < 0.0 || c[i] > 1.0)
      Value(json_[i], indexed(path_, i), file_)
          .fail("colour components must be in 0..1, got " + numberText(c[i]));
  return c.cast<float>();
}

Object::Object(const Value& v) : value_(v) {
  if (!v.json().is_object()) v.fail("expected an object {...}" + got(v.json()));
}

Value Object::field(const std::string& key) const {
  return Value(value_.json().at(key), join(value_.path(), key), value_.file());
}

bool Object::has(const std::string& key) {
  known_.insert(key);
  return value_.json().contains(key);
}

Value Object::required(const std::string& key) {
  if (!has(key)) fail(key, "required field is missing");
  return field(key);
}

void Object::optional(const std::string& key, const std::function<void(const Value&)>& read) {
  if (has(key)) read(field(key));
}

double Object::number(const std::string& key, double fallback) {
  return has(key) ? field(key).number() : fallback;
}

double Object::requiredNumber(const std::string& key) {
  return required(key).number();
}

double Object::number(const std::string& key, double fallback, bool (*ok)(double),
                      const char* rule) {
  const double x = number(key, fallback);
  if (!ok(x)) fail(key, std::string("expected ") + rule + ", got " + numberText(x));
  return x;
}

std::string Object::string(const std::string& key, const std::string& fallback) {
  return has(key) ? field(key).string() : fallback;
}

bool Object::boolean(const std::string& key, bool fallback) {
  return has(key) ? field(key).boolean() : fallback;
}

Eigen::Vector2d Object::requiredVec2(const std::string& key) {
  return required(key).vec2();
}

Eigen::Vector3f Object::colour(const std::string& key, const Eigen::Vector3f& fallback) {
  return has(key) ? field(key).colour() : fallback;
}

void Object::fail(const std::string& key, const std::string& what) const {
  throw WorldError(value_.file(), join(value_.path(), key), what);
}

void Object::finish() const {
  for (const auto& item : value_.json().items()) {
    if (known_.count(item.key())) continue;
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    fail(item.key(), "unknown field (known fields here: " + list + ")");
  }
}

Json parseDocument(const std::string& text, const std::filesystem::path& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw WorldError(file, "", "the file is empty; expected a JSON object {...}");
  // Reject duplicate keys (nlohmann keeps the last one silently), tracking the field path.
  struct Frame {
    bool isArray = false;
    std::size_t index = 0;  // arrays: completed elements
    std::string key;        // objects: the current key
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  auto path = [&stack] {
    std::string p;
    for (const auto& f : stack) p = f.isArray ? indexed(p, f.index) : join(p, f.key);
    return p;
  };
  auto elementDone = [&stack] {
    if (!stack.empty() && stack.back().isArray) ++stack.back().index;
  };
  const Json::parser_callback_t check = [&](int, Json::parse_event_t event, Json& parsed) {
    using E = Json::parse_event_t;
    if (event == E::object_start || event == E::array_start) {
      stack.emplace_back();
      stack.back().isArray = event == E::array_start;
    } else if (event == E::key) {
      auto& top = stack.back();
      top.key = parsed.get<std::string>();
      if (!top.keys.insert(top.key).second) throw WorldError(file, path(), "duplicate field");
    } else if (event == E::object_end || event == E::array_end) {
      stack.pop_back();
      elementDone();
    } else if (event == E::value) {
      elementDone();
    }
    return true;
  };
  const auto detail = [](const Json::exception& e) {  // drop "[json.exception.parse_error.101] "
    const std::string m = e.what();
    const auto p = m.find("] ");
    return p == std::string::npos ? m : m.substr(p + 2);
  };
  try {
    return Json::parse(text, check, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const Json::parse_error& e) {
    std::string m = detail(e);  // "parse error at line 3, column 5: syntax error while ..."
    if (m.rfind("parse error", 0) == 0) m = "JSON syntax error" + m.substr(11);
    if (const std::string near = path(); !near.empty()) m += " (near " + near + ")";
    throw WorldError(file, "", m);
  } catch (const Json::out_of_range& e) {  // e.g. 1e999: "number overflow parsing '1e999'"
    throw WorldError(file, path(), "expected a finite number; " + detail(e));
  } catch (const Json::exception& e) {
    throw WorldError(file, path(), detail(e));
  }
}

bool positive(double x) {
  return x > 0.0;
}
bool nonNegative(double x) {
  return x >= 0.0;
}

}  // namespace visnav::sim::json_fields
