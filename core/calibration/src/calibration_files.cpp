#include "visnav/calibration/calibration_files.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

namespace visnav::calibration {

namespace {

using nlohmann::json;

struct Reader {
  std::filesystem::path file;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw CalibrationFileError(file.string() + ": " + field + ": " + what);
  }
  double number(const json& j, const std::string& field) const {
    if (!j.is_number() || !std::isfinite(j.get<double>())) fail(field, "expected a number");
    return j.get<double>();
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != N)
      fail(field, "expected an array of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i)
      v(i) = number(j[std::size_t(i)], field + "[" + std::to_string(i) + "]");
    return v;
  }
  Eigen::Isometry3d pose(const json& j, const std::string& field) const {
    if (!j.is_object())
      fail(field,
           "expected {\"translation\": [x, y, z], \"quaternion\": [x, y, z, w]} or "
           "{\"matrix\": [[4 x 4]]}");
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    if (j.contains("matrix")) {
      const json& rows = j["matrix"];
      if (!rows.is_array() || rows.size() != 4) fail(field + ".matrix", "expected 4 rows");
      Eigen::Matrix4d a;
      for (int r = 0; r < 4; ++r)
        a.row(r) = vector<4>(rows[std::size_t(r)], field + ".matrix[" + std::to_string(r) + "]")
                       .transpose();
      if ((a.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
        fail(field + ".matrix[3]", "expected [0, 0, 0, 1]");
      const Eigen::Matrix3d r = a.topLeftCorner<3, 3>();
      if ((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4 || r.determinant() < 0)
        fail(field + ".matrix", "the rotation part is not a rotation (orthonormal, det +1)");
      m.linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix();
      m.translation() = a.topRightCorner<3, 1>();
      return m;
    }
    if (!j.contains("translation")) fail(field + ".translation", "missing");
    if (!j.contains("quaternion")) fail(field + ".quaternion", "missing");
    m.translation() = vector<3>(j["translation"], field + ".translation");
    const Eigen::Vector4d q = vector<4>(j["quaternion"], field + ".quaternion");
    if (std::abs(q.norm() - 1.0) > 1e-3)
      fail(field + ".quaternion",
           "not a unit quaternion [x, y, z, w] (norm " + std::to_string(q.norm()) + ")");
    m.linear() = Eigen::Quaterniond(q(3), q(0), q(1), q(2)).normalized().toRotationMatrix();
    return m;
  }
  std::string text(const json& j, const char* key, const std::string& fallback) const {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_string() || j[key].get<std::string>().empty())
      fail(key, "expected a non-empty string");
    return j[key].get<std::string>();
  }
};

json readJson(const std::filesystem::path& file) {
  std::ifstream f(file);
  if (!f) throw CalibrationFileError(file.string() + ": cannot be read");
  try {
    return json::parse(f);
  } catch (const json::exception& e) {
    throw CalibrationFileError(file.string() + ": not JSON: " + e.what());
  }
}

json poseJson(const Eigen::Isometry3d& m) {
  const Eigen::Quaterniond q(m.linear());
  json rows = json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back({m.matrix()(r, 0), m.matrix()(r, 1), m.matrix()(r, 2), m.matrix()(r, 3)});
  return {{"translation", {m.translation().x(), m.translation().y(), m.translation().z()}},
          {"quaternion", {q.x(), q.y(), q.z(), q.w()}},
          {"matrix", rows}};
}

}  // namespace

std::vector<PosePair> loadPosePairs(const std::filesystem::path& file) {
  const Reader rd{file};
  const json doc = readJson(file);
  if (!doc.is_object() || !doc.contains("pairs"))
    rd.fail("pairs", "missing (expected {\"pairs\": [{\"bMt\": POSE, \"cMo\": POSE}, ...]})");
  if (!doc["pairs"].is_array()) rd.fail("pairs", "expected an array");
  std::vector<PosePair> out;
  for (std::size_t i = 0; i < doc["pairs"].size(); ++i) {
    const json& p = doc["pairs"][i];
    const std::string at = "pairs[" + std::to_string(i) + "]";
    if (!p.is_object()) rd.fail(at, "expected {\"bMt\": POSE, \"cMo\": POSE}");
    for (const char* key : {"bMt", "cMo"})
      if (!p.contains(key)) rd.fail(at + "." + key, "missing");
    out.push_back({rd.pose(p["bMt"], at + ".bMt"), rd.pose(p["cMo"], at + ".cMo")});
  }
  return out;
}

void writeExtrinsics(const std::filesystem::path& file, const Extrinsics& e,
                     const HandEyeResult& r) {
  json j;
  j["format"] = "visnav-extrinsics";
  j["parent_frame"] = e.parentFrame;
  j["child_frame"] = e.childFrame;
  j["transform"] = poseJson(e.parentMchild);
  j["hand_eye"] = {{"method", name(r.method)},
                   {"pairs", r.pairs},
                   {"motions", r.residual.motions},
                   {"axis_spread", r.axisSpread},
                   {"residual_rotation_rms_deg", r.residual.rotationRmsDeg},
                   {"residual_rotation_max_deg", r.residual.rotationMaxDeg},
                   {"residual_translation_rms_m", r.residual.translationRmsM},
                   {"residual_translation_max_m", r.residual.translationMaxM}};
  j["ros2_static_transform"] = staticTransformCommand(e);
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream f(tmp);
    if (!f) throw CalibrationFileError(file.string() + ": cannot be written");
    f << std::setprecision(10) << j.dump(2) << "\n";
    if (!f) throw CalibrationFileError(file.string() + ": write failed");
  }
  std::filesystem::rename(tmp, file);
}

Extrinsics loadExtrinsics(const std::filesystem::path& file) {
  const Reader rd{file};
  const json doc = readJson(file);
  if (!doc.is_object()) rd.fail("(top level)", "expected a JSON object");
  if (!doc.contains("format") || doc["format"] != "visnav-extrinsics")  // any JSON type
    rd.fail("format", "expected \"visnav-extrinsics\"");
  if (!doc.contains("transform")) rd.fail("transform", "missing");
  Extrinsics e;
  e.parentFrame = rd.text(doc, "parent_frame", e.parentFrame);
  e.childFrame = rd.text(doc, "child_frame", e.childFrame);
  e.parentMchild = rd.pose(doc["transform"], "transform");
  return e;
}

std::string staticTransformCommand(const Extrinsics& e) {
  const Eigen::Quaterniond q(e.parentMchild.linear());
  const Eigen::Vector3d t = e.parentMchild.translation();
  std::ostringstream s;
  s << std::setprecision(6) << "ros2 run tf2_ros static_transform_publisher --x " << t.x()
    << " --y " << t.y() << " --z " << t.z() << " --qx " << q.x() << " --qy " << q.y() << " --qz "
    << q.z() << " --qw " << q.w() << " --frame-id " << e.parentFrame << " --child-frame-id "
    << e.childFrame;
  return s.str();
}

}  // namespace visnav::calibration
