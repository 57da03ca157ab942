#include "lgt/scenarios/events_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "json_lines.h"
#include "lgt/core/error.h"
#include "lgt/scenarios/manifest.h"

namespace lgt::scenarios {
namespace {

using nlohmann::json;

const std::vector<std::string> kTopKeys = {"radius_m", "window_s", "events"};
// The keys every event may have, then those of each type (docs/formats.md).
const std::vector<std::string> kCommon = {"type",    "name",    "at_s",
                                          "on_edge", "vehicle", "duration_s"};
struct TypeKeys {
  sim::EventKind kind;
  std::vector<std::string> required, optional;
};
const std::vector<TypeKeys> kTypes = {
    {sim::EventKind::kBrake, {"vehicle"}, {"decel_mps2"}},
    {sim::EventKind::kCloseLane, {"lane"}, {}},
    {sim::EventKind::kCloseEdge, {"edge"}, {}},
    {sim::EventKind::kSpeedLimit, {"speed_mps"}, {"lane", "edge"}},
    {sim::EventKind::kSignal, {"tls"}, {"phase", "program"}},
    {sim::EventKind::kSurge, {"factor"}, {}},
};
constexpr double kMaxTimeS = 1e7;

class Parser {
 public:
  Parser(const std::string& text, const std::string& path) : text_(text), path_(path) {}

  EventsFile run() {
    EventsFile out;
    out.path = path_;
    json doc;
    std::vector<internal::JsonProblem> parsed;
    const bool ok = internal::parse_checked(text_, &doc, &parsed);
    if (!parsed.empty()) fail(parsed.front());
    if (!ok) fail({0, "", "does not parse"});
    lines_.emplace(text_);
    if (!doc.is_object()) {
      fail("",
           "an events file is a JSON object {\"events\": [...]}, got " + internal::type_name(doc));
    }
    unknown_keys(doc, "", kTopKeys);
    if (doc.contains("radius_m")) {
      out.settings.radius_m = number(doc["radius_m"], "/radius_m", 0.0, 1e5, true);
    }
    if (doc.contains("window_s")) {
      out.settings.window_s = number(doc["window_s"], "/window_s", 0.0, 3600.0, true);
    }
    if (!doc.contains("events")) fail("", "required key 'events' is missing");
    const json& list = doc["events"];
    if (!list.is_array()) {
      fail("/events", "expected a list of events, got " + internal::type_name(list));
    }
    if (list.empty()) fail("/events", "the list is empty: give at least one event");
    for (std::size_t i = 0; i < list.size(); ++i) {
      out.events.push_back(event(list[i], "/events/" + std::to_string(i)));
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const internal::JsonProblem& p) {
    throw InputError(format_problem(path_, {p.line, p.key, p.message}));
  }
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) {
    fail({lines_ ? lines_->line_of(pointer) : 0, pointer, message});
  }

  void unknown_keys(const json& obj, const std::string& at, const std::vector<std::string>& known) {
    for (const auto& [key, value] : obj.items()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      fail(at + "/" + internal::pointer_token(key), "unknown key" +
                                                        internal::did_you_mean(key, known) +
                                                        "; known keys: " + internal::join(known));
    }
  }

  double number(const json& v, const std::string& at, double lo, double hi, bool lo_open) {
    if (!v.is_number()) fail(at, "expected a number, got " + internal::type_name(v));
    const double x = v.get<double>();
    char range[64];
    std::snprintf(range, sizeof(range), "%s%g, %g]", lo_open ? "(" : "[", lo, hi);
    if (!std::isfinite(x) || x < lo || x > hi || (lo_open && x == lo)) {
      fail(at, v.dump() + " is outside " + range);
    }
    return x;
  }

  std::string text(const json& v, const std::string& at) {
    if (!v.is_string() || v.get<std::string>().empty()) {
      fail(at,
           "expected a non-empty string, got " + (v.is_string() ? "\"\"" : internal::type_name(v)));
    }
    return v.get<std::string>();
  }

  sim::ScriptedEvent event(const json& e, const std::string& at) {
    sim::ScriptedEvent ev;
    ev.line = lines_->line_of(at);
    if (!e.is_object()) {
      fail(at, "an event is an object {\"type\": ..., ...}, got " + internal::type_name(e));
    }
    if (!e.contains("type")) fail(at, "required key 'type' is missing");
    const std::string type = text(e["type"], at + "/type");
    std::vector<std::string> names;
    for (const auto& t : kTypes) names.emplace_back(sim::to_string(t.kind));
    if (!sim::event_kind_from_string(type, &ev.kind)) {
      fail(at + "/type", "unknown event type '" + type + "'" + internal::did_you_mean(type, names) +
                             "; known: " + internal::join(names));
    }
    const TypeKeys& keys = *std::find_if(kTypes.begin(), kTypes.end(),
                                         [&](const TypeKeys& t) { return t.kind == ev.kind; });
    std::vector<std::string> known = kCommon;
    known.insert(known.end(), keys.required.begin(), keys.required.end());
    known.insert(known.end(), keys.optional.begin(), keys.optional.end());
    unknown_keys(e, at, known);
    for (const auto& k : keys.required) {
      if (!e.contains(k)) fail(at, "a " + type + " event needs '" + k + "'");
    }
    const auto has = [&](const char* k) { return e.contains(k); };
    const auto ptr = [&](const char* k) { return at + "/" + k; };
    // The trigger: a time, or a vehicle reaching an edge.
    if (has("at_s") == has("on_edge")) {
      fail(at,
           "give exactly one trigger: 'at_s' (simulated seconds) or 'on_edge' (with "
           "'vehicle': when that vehicle first drives on the edge)");
    }
    if (has("at_s")) ev.at_s = number(e["at_s"], ptr("at_s"), 0.0, kMaxTimeS, false);
    if (has("on_edge")) {
      ev.on_edge = text(e["on_edge"], ptr("on_edge"));
      if (!has("vehicle")) fail(at, "'on_edge' needs 'vehicle': the vehicle that reaches it");
    }
    if (has("vehicle")) ev.vehicle = text(e["vehicle"], ptr("vehicle"));
    if (has("duration_s")) {
      ev.duration_s = number(e["duration_s"], ptr("duration_s"), 0.0, kMaxTimeS, true);
    }
    switch (ev.kind) {
      case sim::EventKind::kBrake:
        if (has("decel_mps2")) {
          ev.decel_mps2 = number(e["decel_mps2"], ptr("decel_mps2"), 0.0, 20.0, true);
        }
        ev.target = ev.vehicle;
        break;
      case sim::EventKind::kCloseLane:
        ev.target = text(e["lane"], ptr("lane"));
        break;
      case sim::EventKind::kCloseEdge:
        ev.target = text(e["edge"], ptr("edge"));
        break;
      case sim::EventKind::kSpeedLimit:
        if (has("lane") == has("edge")) {
          fail(at, "a speed_limit event needs 'lane' or 'edge' (one)");
        }
        ev.target = has("lane") ? text(e["lane"], ptr("lane")) : text(e["edge"], ptr("edge"));
        ev.speed_mps = number(e["speed_mps"], ptr("speed_mps"), 0.0, 100.0, true);
        break;
      case sim::EventKind::kSignal:
        ev.target = text(e["tls"], ptr("tls"));
        if (has("phase") == has("program")) {
          fail(at, "a signal event needs 'phase' or 'program' (one)");
        }
        if (has("phase")) {
          if (!e["phase"].is_number_integer() || e["phase"].get<long long>() < 0 ||
              e["phase"].get<long long>() > 1000) {
            fail(ptr("phase"), "expected a phase index 0..1000, got " + e["phase"].dump());
          }
          ev.phase = e["phase"].get<int>();
        }
        if (has("program")) ev.program = text(e["program"], ptr("program"));
        break;
      case sim::EventKind::kSurge:
        ev.factor = number(e["factor"], ptr("factor"), 0.0, 100.0, true);
        ev.target = "demand";
        break;
    }
    ev.name = has("name") ? text(e["name"], ptr("name")) : type + " " + ev.target;
    return ev;
  }

  const std::string& text_;
  std::string path_;
  std::optional<internal::JsonLineIndex> lines_;
};

}  // namespace

EventsFile parse_events(const std::string& text, const std::string& path) {
  return Parser(text, path).run();
}

EventsFile read_events_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the events file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_events(ss.str(), path);
}

}  // namespace lgt::scenarios
