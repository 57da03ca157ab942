// A small hand-built lane graph and forecast scene: the fixture of the render tests and
// benchmark, and a quick way to see every drawing convention in one picture.
//
//            -E0 (westbound, 2 pieces)         <- opposite direction, double yellow between
//   x=-60 ---------------------------------- 0 | junction J | 16 ------------- 60
//            E0_1 (target lane)                 |  straight  |  E1_1
//            E0_0  dashed, then solid near J    |  + right   |  E1_0 (one-way mark)
//                                                    turn
//                                                      |  E2 (southbound, x = 12)
#pragma once

#include "lgt/maps/lane_graph.h"
#include "lgt/render/scene_renderer.h"

namespace lgt::render {

maps::LaneGraph demo_graph();
// Target "veh0" (car) on E0_1 at (-20, -1.6) heading east at t0 = 12.0 s with 5 s of history,
// a 6 s truth, six predicted modes and its metrics; a truck, a bus and a bicycle around it.
ForecastScene demo_scene();

}  // namespace lgt::render
