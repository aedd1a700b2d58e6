#pragma once
// Painters for the perception products (vision::PerceptionFrame) over camera images, used as
// ImageView overlays (painter already in image pixel coordinates):
//  - keypoints: a circle of radius sigma and an orientation tick along phi (clockwise as shown);
//  - matches against the reference view: a line from each matched feature to where its
//    reference feature lies in the reference image;
//  - flow vectors: from the older to the newer corner position;
//  - the ttc grid of the frontal view (like thesis fig. 3.7 b): per cell ttc in s and
//    confidence, coloured by ttc x confidence, excluded side-wall columns hatched, the chosen
//    heading marked.

#include <QColor>
#include <QSize>
#include <memory>

#include "telemetry_ptr.h"
#include "visnav/vision/perception_pipeline.h"

class QPainter;

namespace visnav::ui {

/// The "perception" product of a telemetry snapshot, or null.
std::shared_ptr<const vision::PerceptionFrame> perceptionOf(const TelemetryPtr& telemetry);

/// ttc x confidence (s) mapped from red (<= 1 s, close) through yellow to green (>= 10 s).
QColor ttcColour(double ttcTimesConfidence);

void paintKeypoints(QPainter& p, const vision::FeatureSet& features);
void paintMatches(QPainter& p, const vision::FeatureProducts& features);
void paintFlow(QPainter& p, const vision::FlowField& flow, const QColor& colour);
/// `image` is the size of the view the grid was computed on.
void paintTtcGrid(QPainter& p, const vision::TimeToContactField& ttc, QSize image);
/// The peripheral ttc of a side view as a caption in its top-left corner.
void paintPeripheralTtc(QPainter& p, const vision::PeripheralTimeToContact& ttc, QSize image);

}  // namespace visnav::ui
