#pragma once
// Geometry of the static objects of a sim::World, in W coordinates (y up). Private to src/render.
//
// Side conventions (W, floor points [x, z]):
//  - the normal of a segment a->b is n = R_y(+90 deg) (b - a), i.e. [dz, -dx] for d = [dx, dz].
//    Standing on the normal side and looking at the segment, a is on the right and b on the
//    left; a poster's picture is drawn upright and unmirrored from that side (its left edge
//    at b).
//  - posters are drawn 5 mm in front of the surface of the wall they lie on (the wall whose
//    centre line or surface contains a->b), on the normal side; without such a wall, 5 mm in
//    front of the line a->b.
//  - an open door's leaf is swung 90 deg about its hinge at a into the normal side; the gap
//    above a door's lintel is closed with the wall that continues the door's line, if any.
//  - a docking station's front face looks along R_y(yaw) * z; marker [x, y] is x along the
//    station's x axis (to the right when facing the front face), y up from the face centre.

#include <osg/Group>

#include "material_library.h"
#include "visnav/sim/world.h"

namespace visnav::simosg {

/// Add floor, ceiling, walls, doors, posters, boxes, cylinders and docking stations.
void addWorldObjects(const sim::World& world, MaterialLibrary& materials, osg::Group& parent);

/// The robot body (base cylinder and mast with the omni camera) at the robot origin.
osg::ref_ptr<osg::Node> makeRobotBody(const sim::RobotConfig& robot, MaterialLibrary& materials);

}  // namespace visnav::simosg
