// The colours and pixel sizes of a rendered frame, shared by the GL scene, the panel and tests.
// Source: sim/render/README.md (what a frame shows); colours picked for contrast on a light floor.
#pragma once

#include "sim/render/vertex_batch.h"

namespace dsloc::style {

inline constexpr Rgba kBackground{250, 250, 247, 255};
inline constexpr Rgba kWall{45, 45, 50, 255};
inline constexpr Rgba kExhibit{150, 125, 95, 255};
inline constexpr Rgba kBeam{110, 200, 110, 150};
inline constexpr Rgba kBeamHit{0, 130, 0, 255};
inline constexpr Rgba kCorruptBeam{235, 70, 70, 170};
inline constexpr Rgba kCorruptHit{200, 0, 0, 255};
inline constexpr Rgba kPerson{245, 150, 30, 255};
inline constexpr Rgba kPersonHeading{110, 60, 0, 255};
inline constexpr Rgba kRobot{30, 90, 220, 255};
inline constexpr Rgba kRobotHeading{255, 255, 255, 255};
inline constexpr Rgba kTrue{30, 90, 220, 255};
inline constexpr Rgba kOdometry{150, 90, 30, 255};
inline constexpr Rgba kEstimate{0, 165, 165, 255};
inline constexpr Rgba kParticle{140, 50, 200, 255};  // alpha from the weight
inline constexpr Rgba kPath{90, 140, 255, 200};
inline constexpr Rgba kGoal{220, 0, 170, 255};
inline constexpr Rgba kScaleBar{20, 20, 20, 255};

// Panel colours.
inline constexpr Rgba kPanel{236, 238, 242, 255};
inline constexpr Rgba kPanelText{25, 25, 30, 255};
inline constexpr Rgba kPanelDim{120, 120, 130, 255};
inline constexpr Rgba kPlaceMarked{255, 190, 40, 255};  // a place holding the token (Fig. 3)
inline constexpr Rgba kPlaceEmpty{255, 255, 255, 255};
inline constexpr Rgba kPlaceOff{210, 210, 215, 255};  // localizer off
inline constexpr Rgba kMeasureOk{60, 170, 80, 255};
inline constexpr Rgba kMeasureBad{220, 80, 60, 255};

// Sizes in pixels at 1280x720 (scaled with FrameLayout::text_scale()).
inline constexpr double kTrailPx = 2.0;
inline constexpr double kPathPx = 2.0;
inline constexpr double kHitPx = 2.0;       // half side of a hit-point square
inline constexpr double kParticlePx = 9.0;  // arrow length at full weight
inline constexpr double kPosePx = 22.0;     // pose arrow length
inline constexpr double kGoalPx = 7.0;

}  // namespace dsloc::style
