// Events files (lgt run --events): what parses, and the one line every mistake gets.
#include "lgt/scenarios/events_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lgt/core/error.h"

namespace lgt::scenarios {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_events(text, "ev.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(EventsFile, ParsesEveryTypeWithDefaultsAndLines) {
  const EventsFile f = parse_events(R"({
  "radius_m": 80,
  "events": [
    {"type": "brake", "vehicle": "v1", "at_s": 12.5},
    {"type": "close_lane", "lane": "e_0", "at_s": 20, "duration_s": 30, "name": "works"},
    {"type": "close_edge", "edge": "e", "on_edge": "f", "vehicle": "v2"},
    {"type": "speed_limit", "edge": "e", "speed_mps": 5, "at_s": 1},
    {"type": "signal", "tls": "J", "phase": 2, "at_s": 3},
    {"type": "surge", "factor": 2.5, "at_s": 4}
  ]
})",
                                    "ev.json");
  EXPECT_EQ(f.settings.radius_m, 80.0);
  EXPECT_EQ(f.settings.window_s, 30.0);
  ASSERT_EQ(f.events.size(), 6u);
  const auto& b = f.events[0];
  EXPECT_EQ(b.kind, sim::EventKind::kBrake);
  EXPECT_EQ(b.line, 4);
  EXPECT_EQ(b.at_s, 12.5);
  EXPECT_EQ(b.decel_mps2, 7.5);
  EXPECT_TRUE(std::isnan(b.duration_s));
  EXPECT_EQ(b.name, "brake v1");
  EXPECT_EQ(f.events[1].name, "works");
  EXPECT_EQ(f.events[1].duration_s, 30.0);
  EXPECT_EQ(f.events[2].on_edge, "f");
  EXPECT_EQ(f.events[2].vehicle, "v2");
  EXPECT_TRUE(std::isnan(f.events[2].at_s));
  EXPECT_EQ(f.events[3].target, "e");
  EXPECT_EQ(f.events[3].speed_mps, 5.0);
  EXPECT_EQ(f.events[4].phase, 2);
  EXPECT_EQ(f.events[4].line, 8);
  EXPECT_EQ(f.events[5].factor, 2.5);
}

TEST(EventsFile, MistakesNameFileLineAndKey) {
  EXPECT_EQ(error_of("{\"events\": [\n{\"type\": \"brake\", \"at_s\": 1}]}"),
            "ev.json:2: key 'events[0]': a brake event needs 'vehicle'");
  EXPECT_EQ(error_of("{\"events\": [{\"type\": \"surge\", \"factor\": 0, \"at_s\": 1}]}"),
            "ev.json:1: key 'events[0].factor': 0 is outside (0, 100]");
  EXPECT_EQ(error_of("{\"events\": [{\"type\": \"surge\", \"factor\": 2}]}"),
            "ev.json:1: key 'events[0]': give exactly one trigger: 'at_s' (simulated seconds) or "
            "'on_edge' (with 'vehicle': when that vehicle first drives on the edge)");
  EXPECT_EQ(error_of("{\"events\": [{\"type\": \"signal\", \"tls\": \"J\", \"at_s\": 1}]}"),
            "ev.json:1: key 'events[0]': a signal event needs 'phase' or 'program' (one)");
  EXPECT_EQ(error_of("{\"events\": [{\"type\": \"signal\", \"tls\": \"J\", \"phase\": 1.5, "
                     "\"at_s\": 1}]}"),
            "ev.json:1: key 'events[0].phase': expected a phase index 0..1000, got 1.5");
  EXPECT_EQ(error_of("{\"events\": []}"),
            "ev.json:1: key 'events': the list is empty: give at least one event");
  EXPECT_EQ(error_of("{\"radius\": 5, \"events\": []}"),
            "ev.json:1: key 'radius': unknown key (did you mean 'radius_m'?); known keys: "
            "radius_m, window_s, events");
  EXPECT_EQ(error_of("[1]"),
            "ev.json:1: an events file is a JSON object {\"events\": [...]}, "
            "got a list");
  EXPECT_EQ(error_of("{\"events\": [{\"type\": \"surge\", \"factor\": 2, \"at_s\": 1, "
                     "\"at_s\": 2}]}"),
            "ev.json:1: key 'at_s' appears twice in one object (JSON would keep only the last)");
  EXPECT_NE(error_of("{\"events\": [{\"type\": \"surge\", \"factor\": 1e999, \"at_s\": 1}]}")
                .find("ev.json:1: key 'factor': number 1e999 is beyond the range of a double"),
            std::string::npos);
  EXPECT_EQ(error_of("{\"events\": [{\"type\": \"brake\", \"vehicle\": \"\", \"at_s\": 1}]}"),
            "ev.json:1: key 'events[0].vehicle': expected a non-empty string, got \"\"");
}

TEST(EventsFile, MissingFileIsOneLine) {
  try {
    read_events_file("/nonexistent/ev.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/ev.json: cannot open the events file");
  }
}

}  // namespace
}  // namespace lgt::scenarios
