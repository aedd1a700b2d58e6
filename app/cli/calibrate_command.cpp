// visnav-cli calibrate mirror | hand-eye (docs/calibration.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "commands.h"
#include "visnav/calibration/calibration_files.h"
#include "visnav/calibration/image_circle.h"

namespace visnav::cli {

namespace {

double number(const CliArgs& a, const std::string& name, double fallback) {
  const auto v = a.value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used == v->size()) return d;
  } catch (const std::exception&) {
  }
  throw UsageError("--" + name + " wants a number, not \"" + *v + "\"");
}

int mirror(const std::vector<std::string>& args) {
  const CliArgs a(args, {"json", "min-elevation", "max-elevation"}, {});
  if (a.positional().empty()) throw UsageError("calibrate mirror needs one or more omni images");
  std::vector<cv::Mat> images;
  for (const auto& file : a.positional()) {
    cv::Mat im = cv::imread(file, cv::IMREAD_COLOR);
    if (im.empty()) throw std::runtime_error(file + ": not an image (cannot be decoded)");
    images.push_back(im);
  }
  geometry::ParabolicOmniModel nominal;
  nominal.minElevationDeg = number(a, "min-elevation", nominal.minElevationDeg);
  nominal.maxElevationDeg = number(a, "max-elevation", nominal.maxElevationDeg);
  calibration::ImageCircle c;
  try {
    c = calibration::estimateImageCircle(images);
  } catch (const calibration::ImageCircleError& e) {
    std::cerr << "visnav-cli: " << a.positional().front()
              << (images.size() > 1 ? " (and the others)" : "") << ": " << e.what() << "\n";
    return 3;
  }
  nlohmann::json out;
  out["image_circle"] = {{"centre", {c.cx, c.cy}},
                         {"radius", c.radius},
                         {"width", c.width},
                         {"height", c.height},
                         {"edge_points", c.edgePoints},
                         {"inliers", c.inliers},
                         {"rms_px", c.rmsPx},
                         {"sector_coverage", c.sectorCoverage},
                         {"rim_contrast", c.rimContrast},
                         {"images", images.size()}};
  std::printf(
      "image circle: centre (%.2f, %.2f) px, radius %.2f px; %d of %d edge points on it, "
      "rms %.2f px\n",
      c.cx, c.cy, c.radius, c.inliers, c.edgePoints, c.rmsPx);
  try {
    const auto m = calibration::mirrorModel(c, nominal);
    out["mirror"] = {{"size", m.size},
                     {"h", m.h},
                     {"min_elevation_deg", m.minElevationDeg},
                     {"max_elevation_deg", m.maxElevationDeg}};
  } catch (const calibration::ImageCircleError& e) {
    // Off the image centre, or not a square image: the opencv-camera crops a square around
    // mirror.centre (docs/hardware.md), just large enough for the disc.
    std::cout << "note: " << e.what() << "; written with mirror.centre (opencv-camera crops)\n";
    calibration::ImageCircle centred = c;
    centred.width = centred.height = 2 * int(std::ceil(c.radius)) + 2;
    centred.cx = centred.cy = 0.5 * (centred.width - 1);
    const auto m = calibration::mirrorModel(centred, nominal);
    out["mirror"] = {{"size", m.size},
                     {"h", m.h},
                     {"min_elevation_deg", m.minElevationDeg},
                     {"max_elevation_deg", m.maxElevationDeg},
                     {"centre", {c.cx, c.cy}}};
    out["camera"] = {{"width", c.width}, {"height", c.height}};
  }
  std::cout << "mirror settings (the omni camera's \"mirror\", docs/hardware.md):\n  "
            << out["mirror"].dump() << "\n";
  if (out.contains("camera"))
    std::cout << "with the camera's \"width\": " << c.width << ", \"height\": " << c.height << "\n";
  if (auto file = a.value("json")) writeJson(*file, out);
  return 0;
}

int handEye(const std::vector<std::string>& args) {
  const CliArgs a(args, {"method", "out", "parent-frame", "child-frame"}, {});
  if (a.positional().size() != 1)
    throw UsageError("calibrate hand-eye needs one pose-pair file (docs/calibration.md)");
  calibration::HandEyeSettings s;
  try {
    s.method = calibration::handEyeMethod(a.value("method").value_or("park"));
  } catch (const calibration::HandEyeError& e) {
    throw UsageError(e.what());
  }
  const auto pairs = calibration::loadPosePairs(a.positional().front());
  calibration::HandEyeResult r;
  try {
    r = calibration::solveHandEye(pairs, s);
  } catch (const calibration::HandEyeError& e) {
    std::cerr << "visnav-cli: " << a.positional().front() << ": " << e.what() << "\n";
    return 3;
  }
  calibration::Extrinsics e;
  e.parentFrame = a.value("parent-frame").value_or(e.parentFrame);
  e.childFrame = a.value("child-frame").value_or(e.childFrame);
  e.parentMchild = r.tMc;
  const Eigen::Vector3d t = r.tMc.translation();
  const Eigen::Quaterniond q(r.tMc.linear());
  std::printf(
      "hand-eye (%s, %d pairs, %d motions): camera in tool frame t = (%.4f, %.4f, %.4f) m, "
      "q = (%.5f, %.5f, %.5f, %.5f) [x y z w]\n",
      calibration::name(r.method).c_str(), r.pairs, r.residual.motions, t.x(), t.y(), t.z(), q.x(),
      q.y(), q.z(), q.w());
  std::printf(
      "residual of AX = XB: rotation %.3f deg rms (max %.3f), translation %.2f mm rms "
      "(max %.2f)\n",
      r.residual.rotationRmsDeg, r.residual.rotationMaxDeg, 1e3 * r.residual.translationRmsM,
      1e3 * r.residual.translationMaxM);
  std::cout << calibration::staticTransformCommand(e) << "\n";
  if (auto file = a.value("out")) {
    calibration::writeExtrinsics(*file, e, r);
    calibration::loadExtrinsics(*file);  // what was written reads back
    std::cout << "written: " << *file << "\n";
  }
  return 0;
}

}  // namespace

int calibrateCommand(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("calibrate needs a subcommand: mirror or hand-eye");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "mirror") return mirror(rest);
  if (args[0] == "hand-eye") return handEye(rest);
  throw UsageError("unknown calibrate subcommand '" + args[0] + "' (mirror, hand-eye)");
}

}  // namespace visnav::cli
