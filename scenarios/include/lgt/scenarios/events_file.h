// Events files (lgt run --events FILE.json; format in docs/formats.md, "Events file"):
//
//   {"radius_m": 150, "window_s": 30,
//    "events": [{"type": "brake", "vehicle": "cv.5", "at_s": 120, "decel_mps2": 8},
//               {"type": "close_lane", "lane": "road_0", "at_s": 200, "duration_s": 60}]}
//
// Every problem is an lgt::InputError "<file>:<line>: key '<key>': <what>"; the ids of
// lanes, edges and traffic lights are checked later against the loaded network
// (sim::EventScript::check), with the same file:line.
#pragma once

#include <string>
#include <vector>

#include "lgt/sim/events.h"

namespace lgt::scenarios {

struct EventsFile {
  std::string path;
  sim::EventSettings settings;
  std::vector<sim::ScriptedEvent> events;
};

EventsFile read_events_file(const std::string& path);
// The same from text (`path` names it in messages): for tests and fuzzing.
EventsFile parse_events(const std::string& text, const std::string& path);

}  // namespace lgt::scenarios
