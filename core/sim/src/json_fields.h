#pragma once
// Private to core/sim: checked reading of an untrusted JSON document. Every failure throws
// WorldError naming the file and the field path ("doors[3].a"), so a user can fix the file.

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace visnav::sim::json_fields {

using Json = nlohmann::json;

/// "doors[3]" + "a" -> "doors[3].a"; "" + "robot" -> "robot".
std::string join(const std::string& path, const std::string& key);
std::string indexed(const std::string& path, std::size_t i);

/// Parse text as JSON (// and /* */ comments allowed); syntax errors, an empty text and
/// duplicate keys throw WorldError.
Json parseDocument(const std::string& text, const std::filesystem::path& file);

/// A JSON value with its field path, for typed, range-checked reads.
class Value {
 public:
  Value(const Json& json, std::string path, const std::filesystem::path& file)
      : json_(json), path_(std::move(path)), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const;
  const Json& json() const { return json_; }
  const std::string& path() const { return path_; }
  const std::filesystem::path& file() const { return file_; }

  double number() const;  ///< finite
  int integer(int lo, int hi) const;
  bool boolean() const;
  std::string string() const;
  Eigen::Vector2d vec2() const;    ///< [a, b]
  Eigen::Vector3d vec3() const;    ///< [a, b, c]
  Eigen::Vector3f colour() const;  ///< [r, g, b] each in [0, 1]
  std::vector<Value> array() const;

 private:
  const Json& json_;
  std::string path_;
  const std::filesystem::path& file_;
};

/// A JSON object whose keys are read one by one; finish() rejects any key never asked for
/// (typos) and lists the known ones. Absent optional keys keep the caller's default.
class Object {
 public:
  explicit Object(const Value& v);

  bool has(const std::string& key);
  Value required(const std::string& key);
  /// Calls read(value) only when the key is present.
  void optional(const std::string& key, const std::function<void(const Value&)>& read);

  double number(const std::string& key, double fallback);
  double requiredNumber(const std::string& key);
  /// A number that must satisfy ok(x); otherwise fails with "expected <rule>, got x".
  double number(const std::string& key, double fallback, bool (*ok)(double), const char* rule);
  std::string string(const std::string& key, const std::string& fallback);
  bool boolean(const std::string& key, bool fallback);
  Eigen::Vector2d requiredVec2(const std::string& key);
  Eigen::Vector3f colour(const std::string& key, const Eigen::Vector3f& fallback);

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  void finish() const;
  const std::string& path() const { return value_.path(); }
  const std::filesystem::path& file() const { return value_.file(); }

 private:
  Value field(const std::string& key) const;
  Value value_;
  std::set<std::string> known_;
};

bool positive(double x);
bool nonNegative(double x);

}  // namespace visnav::sim::json_fields
