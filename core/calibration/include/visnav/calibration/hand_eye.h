#pragma once
// Hand-eye calibration of a camera on a robot's tool (eye-in-hand): the camera's pose in the
// tool frame, tMc = X, from pairs of a tool pose in the robot base (bMt, the robot's forward
// kinematics) and the pose of a fixed target in the camera (cMo, e.g. solvePnP on a
// chessboard). Between two pairs i, j the tool moves by A = bMt_i^-1 bMt_j and the camera by
// B = cMo_i cMo_j^-1, and A X = X B (docs/calibration.md). Solved by OpenCV's
// calibrateHandEye (Tsai-Lenz, Park-Martin, Horaud, Andreff or Daniilidis).

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace visnav::calibration {

/// Too few pairs, degenerate motions or bad input; the message says which and what to do.
class HandEyeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PosePair {
  Eigen::Isometry3d bMt = Eigen::Isometry3d::Identity();  ///< tool in robot base
  Eigen::Isometry3d cMo = Eigen::Isometry3d::Identity();  ///< target in camera
};

enum class HandEyeMethod { Tsai, Park, Horaud, Andreff, Daniilidis };
HandEyeMethod handEyeMethod(const std::string& name);  ///< "tsai", "park", ...; throws
std::string name(HandEyeMethod m);

struct HandEyeSettings {
  HandEyeMethod method = HandEyeMethod::Park;
  /// Refusal: a relative tool rotation below this does not count as a motion, and the motions'
  /// rotation axes must spread: the second eigenvalue of their scatter matrix over the first
  /// (0 = all about one axis) at least minAxisSpread.
  double minRotationDeg = 5.0;
  double minAxisSpread = 0.02;
};

/// Residual of A X = X B over all pairs i < j: the rotation angle and translation of
/// (A X)^-1 (X B).
struct HandEyeResidual {
  double rotationRmsDeg = 0, rotationMaxDeg = 0;
  double translationRmsM = 0, translationMaxM = 0;
  int motions = 0;
};

struct HandEyeResult {
  Eigen::Isometry3d tMc = Eigen::Isometry3d::Identity();  ///< X: camera in tool frame
  HandEyeMethod method = HandEyeMethod::Park;
  HandEyeResidual residual;
  int pairs = 0;
  double axisSpread = 0;  ///< as in HandEyeSettings::minAxisSpread
};

/// Throws HandEyeError with fewer than 3 pairs, fewer than 2 motions of minRotationDeg, or
/// rotations all about one axis (X's translation along it is then unobservable).
HandEyeResult solveHandEye(const std::vector<PosePair>& pairs,
                           const HandEyeSettings& settings = {});

HandEyeResidual handEyeResidual(const std::vector<PosePair>& pairs, const Eigen::Isometry3d& tMc);

}  // namespace visnav::calibration
