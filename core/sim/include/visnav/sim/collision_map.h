#pragma once
// The solid geometry of a world as 2D floor shapes: walls, closed doors, boxes, cylinders and
// docking stations. The robot is a circle.

#include <Eigen/Core>
#include <vector>

#include "visnav/sim/world.h"

namespace visnav::sim {

class CollisionMap {
 public:
  explicit CollisionMap(const World& world);
  /// True when a circle of `radius` at floor point p overlaps any solid shape.
  bool collides(const Eigen::Vector2d& p, double radius) const;
  /// Distance from p to the nearest solid surface (metres; 0 inside).
  double clearance(const Eigen::Vector2d& p) const;

 private:
  struct Segment {
    Eigen::Vector2d a, b;
    double halfThickness;
  };
  struct Circle {
    Eigen::Vector2d c;
    double r;
  };
  struct Rect {
    Eigen::Vector2d c, half;
    double yaw;
  };
  std::vector<Segment> segments_;  // walls and closed doors
  std::vector<Circle> circles_;    // pillars
  std::vector<Rect> rects_;        // boxes and docking stations
};

}  // namespace visnav::sim
