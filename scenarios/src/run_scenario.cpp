#include "lgt/scenarios/run_scenario.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>

#include "lgt/core/error.h"
#include "lgt/core/progress.h"
#include "lgt/core/run_files.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/summary.h"
#include "lgt/predictor/factory.h"
#include "lgt/scenarios/events_file.h"
#include "lgt/scenarios/plot.h"
#include "lgt/scenarios/report.h"
#include "lgt/sim/observers.h"
#include "lgt/sim/results.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;

// The request's drive options as a selection; classes and edges checked against the class
// names and the network (lgt::InputError).
sim::DriveSelection drive_selection_of(const RunRequest& rq, const maps::LaneGraph& graph,
                                       const std::string& net) {
  const DriveRequest& a = rq.drive;
  sim::DriveSelection d;
  d.mode = a.mode;
  d.ids = a.ids;
  d.seed = static_cast<std::uint64_t>(rq.seed);
  d.share = a.share;
  for (const auto& name : a.classes) {
    sim::AgentClass c;
    if (!sim::agent_class_from_string(name, &c)) {
      throw InputError("--drive-class: unknown class '" + name +
                       "' (car, bus, truck, motorcycle, bicycle, other)");
    }
    d.classes.push_back(c);
  }
  if (!a.from_edges.empty()) {
    std::set<std::string> edges;
    for (const auto& s : graph.segments()) {
      const auto underscore = s.sumo_lane.rfind('_');
      edges.insert(s.sumo_lane.substr(0, underscore));
    }
    for (const auto& e : a.from_edges) {
      if (edges.count(e) == 0) {
        throw InputError("--drive-from: " + net + " has no edge '" + e + "' with a drivable lane");
      }
    }
    d.from_edges = a.from_edges;
  }
  // A class or edge filter alone selects every vehicle it lets through.
  if (d.share <= 0.0 && (!d.classes.empty() || !d.from_edges.empty())) d.share = 1.0;
  return d;
}

// The model the manifest records: a TorchScript module's absolute path, else -m's.
std::string model_of(const RunRequest& rq) {
  const std::string prefix = "torchscript:";
  if (rq.predictor.rfind(prefix, 0) == 0) {
    return fs::absolute(rq.predictor.substr(prefix.size())).lexically_normal().string();
  }
  return rq.model;
}

// A file name part from an event's name: letters, digits, '-' and '_' kept, the rest '_'.
std::string slug(const std::string& name) {
  std::string out;
  for (const unsigned char c : name) out += std::isalnum(c) || c == '-' || c == '_' ? char(c) : '_';
  return out.substr(0, 60);
}

// One timeline per fired event: minFDE6 of the forecasts around it by forecast time,
// relative to the event's start, with the before level and the event's start and end.
std::vector<fs::path> write_event_plots(const fs::path& folder,
                                        const std::vector<sim::EventReport>& reports) {
  std::vector<fs::path> written;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const sim::EventReport& r = reports[i];
    if (!r.fired || r.timeline.empty()) continue;
    LineChart c;
    c.title = r.event.name + " at " +
              std::to_string(static_cast<long long>(std::lround(r.start_s))) + " s";
    c.x_label = "forecast time t0 - event start (s)";
    c.y_label = "minFDE6 (m)";
    Series err{"minFDE6 around the event (1 s bins)", {}, {}};
    double top = 0.0;
    for (std::size_t b = 0; b < r.timeline.size(); ++b) {
      err.x.push_back(r.timeline_start_s + static_cast<double>(b) + 0.5 - r.start_s);
      err.y.push_back(r.timeline[b].min_fde6());
      if (std::isfinite(err.y.back())) top = std::max(top, err.y.back());
    }
    const double x0 = err.x.front(), x1 = err.x.back();
    for (double t = 10.0 * std::ceil(x0 / 10.0); t <= x1; t += 10.0) c.x_ticks.push_back(t);
    c.series.push_back(std::move(err));
    if (r.before.count > 0) {
      c.series.push_back({"before level", {x0, x1}, {r.before.min_fde6(), r.before.min_fde6()}});
    }
    c.series.push_back({"event start", {0.0, 0.0}, {0.0, top}});
    c.series.push_back({"event end", {r.end_s - r.start_s, r.end_s - r.start_s}, {0.0, top}});
    fs::create_directories(folder);
    const fs::path png = folder / (std::to_string(i + 1) + "-" + slug(r.event.name) + ".png");
    write_line_charts_png(png.string(), {c}, 720, 380);
    written.push_back(png);
  }
  return written;
}

nlohmann::json null_unless(bool set, nlohmann::json value) {
  return set ? std::move(value) : nlohmann::json(nullptr);
}

}  // namespace

render::SnapshotPolicy effective_policy(const SnapshotRequest& s) {
  render::SnapshotPolicy p = s.policy;
  if (!s.animate.empty()) p.vehicle_id = s.animate;
  if (p.every_s <= 0.0 && p.worst_k == 0 && !p.misses_only && p.vehicle_id.empty()) {
    if (s.at_events > 0) {
      p.enabled = false;
    } else {
      p.worst_k = 12;
    }
  }
  return p;
}

struct ScenarioRun::Impl {
  RunRequest rq;
  std::string scenario, net;
  maps::LaneGraph graph;
  std::unique_ptr<predictor::Predictor> predictor;
  std::string predictor_name;
  sim::DriveSelection drive;
  std::optional<EventsFile> events;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  bool ran = false;
};

ScenarioRun::ScenarioRun(RunRequest request) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.rq = std::move(request);
  const RunRequest& rq = m.rq;
  m.scenario = core::scenario_name(rq.sumocfg);
  m.net = sim::net_file_of_sumocfg(rq.sumocfg);
  m.graph = maps::build_lane_graph(m.net);
  m.predictor = predictor::make_predictor(rq.predictor, rq.model, rq.threads);
  m.predictor_name = m.predictor->name();
  m.drive = drive_selection_of(rq, m.graph, m.net);
  if (!rq.events_file.empty()) m.events = read_events_file(rq.events_file);
  if (const std::string note = maps::junction_lane_note(m.graph, m.net); rq.log && !note.empty()) {
    *rq.log << "lgt run: note: " << note << "\n";
  }
  if (rq.log && rq.predictor == "default" && m.predictor->name() != "lgt") {
    *rq.log << "lgt run: note: no shipped LGT weights at " << predictor::default_model_path()
            << "; forecasting with the lane-following baseline\n";
  }
}

ScenarioRun::~ScenarioRun() = default;
const std::string& ScenarioRun::scenario() const { return impl_->scenario; }
const std::string& ScenarioRun::predictor() const { return impl_->predictor_name; }

RunOutcome ScenarioRun::run(const fs::path& dir) {
  Impl& m = *impl_;
  if (m.ran) throw std::logic_error("ScenarioRun::run: called twice");
  m.ran = true;
  const RunRequest& rq = m.rq;
  const maps::LaneGraph& graph = m.graph;
  const std::string& net = m.net;
  std::ostream* log = rq.log;
  RunOutcome out;
  out.dir = dir;
  out.scenario = m.scenario;
  out.seed = rq.seed;
  out.predictor = m.predictor_name;
  if (log && rq.progress) {
    *log << "lgt run: " << out.scenario << " (" << rq.sumocfg << "), predictor " << out.predictor
         << ", seed " << rq.seed << ", scale " << rq.scale << ", " << graph.size()
         << " lane segments\n";
  }
  sim::SessionOptions so;
  so.sumocfg = rq.sumocfg;
  so.seed = rq.seed;
  so.demand_scale = rq.scale;
  so.end_s = rq.end_s;
  // A closed lane or edge can leave a vehicle's route without a connection: SUMO then drops
  // that vehicle with a warning instead of stopping the run.
  if (m.events && std::any_of(m.events->events.begin(), m.events->events.end(), [](const auto& e) {
        return e.kind == sim::EventKind::kCloseLane || e.kind == sim::EventKind::kCloseEdge;
      })) {
    so.extra_args.insert(so.extra_args.end(), {"--ignore-route-errors", "true"});
  }

  // SUMO first: the events file's lanes, edges and lights are checked against the loaded
  // network before any file of the run is written.
  std::optional<sim::Session> session;  // reset before the counterfactual run's
  session.emplace(so);
  std::optional<sim::EventScript> events;
  if (m.events) {
    events.emplace(m.events->events, m.events->settings, m.events->path);
    events->check(*session);
  }
  sim::RunRecorder recorder(dir, out.scenario, rq.save_forecasts);
  // Pictures are drawn on the snapshot writer's own thread, so snapshots do not keep the
  // loop serial (an OSMesa context belongs to the thread that made it).
  std::optional<render::SnapshotTaker> snapshots;
  if (rq.snapshots) {
    snapshots.emplace(dir, graph, effective_policy(*rq.snapshots), rq.snapshots->picture);
  }

  core::Progress progress(rq.progress);
  sim::ProgressPrinter progress_printer(progress);
  sim::LoopOptions lo;
  lo.scenario = out.scenario;
  lo.predict_every_s = rq.predict_every_s;
  lo.min_history_s = rq.min_history_s;
  lo.pipelined = !rq.serial;
  lo.drive = m.drive;
  lo.lane_graph = &graph;  // the off-road check of graded forecasts
  lo.stop = rq.stop;
  lo.observers = {&recorder, &progress_printer};
  if (snapshots) lo.observers.push_back(&*snapshots);
  if (events) {
    lo.observers.push_back(&*events);
    lo.step_hooks.push_back(&*events);
    if (snapshots) snapshots->picture_events(&*events, rq.snapshots->at_events);
  }
  const auto forecast = [&](const sim::SceneSnapshot& s, const sim::History& h,
                            const std::vector<std::string>& targets) {
    return m.predictor->predict({&s, &h, &graph, targets});
  };
  out.loop = sim::run_closed_loop(*session, forecast, lo);
  out.drive = lo.drive;
  const sim::LoopResult& r = out.loop;
  progress.done();
  out.stop_signal = r.stopped && rq.stop ? rq.stop->load() : 0;
  session.reset();  // libsumo holds one simulation per process
  if (!lo.drive.empty() && rq.drive.counterfactual && !r.stopped && !r.driven_spans.empty()) {
    // The same run left to SUMO: same seed, scale and scripted events, nobody driven.
    if (log && rq.progress) {
      *log << "lgt run: the counterfactual: the same run undriven, to measure the "
           << r.driven_spans.size() << " driven vehicles as SUMO drives them\n";
    }
    const auto t0 = std::chrono::steady_clock::now();
    sim::Session undriven(so);
    std::optional<sim::EventScript> same_events;
    std::vector<sim::StepHook*> hooks;
    if (m.events) {
      same_events.emplace(m.events->events, m.events->settings, m.events->path);
      hooks.push_back(&*same_events);
    }
    out.loop.drive_realism.undriven = sim::measure_undriven(
        undriven, r.driven_spans, hooks, r.drive_realism.accel_limit_mps2, &graph, rq.stop);
    out.counterfactual_wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!out.loop.drive_realism.undriven && rq.stop && rq.stop->load() != 0) {
      out.stop_signal = rq.stop->load();  // lgt run exits 130/143, as for the run itself
      out.counterfactual_interrupted = true;
    }
  }

  if (snapshots) {
    const std::string& animate = rq.snapshots->animate;
    const fs::path animation =
        animate.empty() ? "" : snapshots->folder() / (animate + "." + rq.snapshots->animate_format);
    const auto done = snapshots->finish(
        out.scenario + " — " + out.predictor + ", seed " + std::to_string(rq.seed), animate,
        animation);
    if (log && !animate.empty() && !done.animation_written) {
      *log << "lgt run: note: fewer than two graded forecasts of " << animate
           << ", no animation written\n";
    }
    out.pictures = done.pictures;
    out.snapshot_index = snapshots->folder() / "index.html";
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - m.start).count();

  nlohmann::json manifest = rq.manifest_base;
  manifest.update(
      {{"scenario", out.scenario},
       {"sumocfg", fs::absolute(rq.sumocfg).lexically_normal().string()},
       {"net_file", fs::absolute(net).lexically_normal().string()},
       {"seed", rq.seed},
       {"scale", rq.scale},
       {"predictor", out.predictor},
       {"model", model_of(rq)},
       {"threads", rq.threads},
       {"predict_every_s", rq.predict_every_s},
       {"min_history_s", rq.min_history_s},
       {"end_s", null_unless(rq.end_s > 0.0, rq.end_s)},
       {"interrupted", out.stop_signal != 0},
       {"interrupted_by",
        out.stop_signal != 0 ? nlohmann::json(signal_name(out.stop_signal)) : nlohmann::json()},
       {"interrupted_during", out.counterfactual_interrupted ? nlohmann::json("counterfactual")
                              : r.stopped                    ? nlohmann::json("run")
                                                             : nlohmann::json()},
       {"snapshots", out.pictures},
       {"wall_s", out.wall_s},
       {"drive", rq.drive.ids},
       {"drive_share", lo.drive.share},
       {"drive_classes", rq.drive.classes},
       {"drive_from", rq.drive.from_edges},
       {"driven", r.driven},
       {"counterfactual", rq.drive.counterfactual && !lo.drive.empty()}});
  manifest.update(sim::to_json(r));
  manifest["timing_s"]["snapshots_loop"] = snapshots ? snapshots->loop_seconds() : 0.0;
  manifest["timing_s"]["snapshots_drawing"] = snapshots ? snapshots->drawing_seconds() : 0.0;
  if (out.counterfactual_wall_s > 0.0) {
    manifest["timing_s"]["counterfactual"] = out.counterfactual_wall_s;
  }
  nlohmann::json metrics = sim::to_json(r.metrics);
  if (events) {
    out.events = events->reports(r.sim_time_s);
    out.event_radius_m = m.events->settings.radius_m;
    metrics["events"] = sim::to_json(out.events, m.events->settings);
    metrics["events"]["file"] = fs::absolute(m.events->path).lexically_normal().string();
    out.event_plots = write_event_plots(dir / "events", out.events);
  }
  metrics["manifest"] = manifest;
  recorder.commit();
  write_file_atomic((dir / "metrics.json").string(), metrics.dump(2) + "\n");
  // The page is a view of the files above: if it fails, the run's results still stand.
  try {
    write_run_report(dir);
    out.report = dir / "report.html";
  } catch (const std::exception& e) {
    if (log) *log << "lgt run: note: no report.html: " << e.what() << "\n";
  }
  return out;
}

namespace {
void print_events(std::ostream& out, const RunOutcome& o) {
  char head[160];
  std::snprintf(head, sizeof(head),
                "events (forecasts within %.0f m; minFDE6 m / MR6 / count, before - affected - "
                "after):\n",
                o.event_radius_m);
  out << head;
  for (const auto& r : o.events) {
    char buf[320];
    if (!r.fired) {
      std::snprintf(buf, sizeof(buf), "  %-28s %s\n", r.event.name.c_str(), r.skipped.c_str());
      out << buf;
      continue;
    }
    const auto w = [](const sim::EventWindow& x) {
      char b[64];
      if (x.count == 0) return std::string("-");
      std::snprintf(b, sizeof(b), "%.2f / %.2f / %zu", x.min_fde6(), x.mr6(), x.count);
      return std::string(b);
    };
    std::string rec = "not recovered in the window";
    if (r.recovery_s) {
      char b[64];
      std::snprintf(b, sizeof(b), "recovered %.0f s after the start", *r.recovery_s);
      rec = b;
    }
    std::snprintf(buf, sizeof(buf), "  %-28s %7.1f-%7.1f s   %s - %s - %s; %s\n",
                  r.event.name.c_str(), r.start_s, r.end_s, w(r.before).c_str(),
                  w(r.affected).c_str(), w(r.after).c_str(), rec.c_str());
    out << buf;
  }
  if (!o.event_plots.empty()) {
    out << "event timelines: " << o.event_plots.size() << " pictures in "
        << o.event_plots.front().parent_path().string() << "\n";
  }
}
}  // namespace

void print_run_summary(std::ostream& out, std::ostream& err, const RunOutcome& o, bool quiet) {
  const sim::LoopResult& r = o.loop;
  if (!quiet) {
    out << "\n"
        << o.scenario << " — " << o.predictor << ", seed " << o.seed << ", " << r.sim_time_s
        << " s simulated in " << std::fixed << std::setprecision(1) << o.wall_s << " s wall, "
        << r.forecasts << " forecasts, up to " << r.max_vehicles << " vehicles\n";
    out.unsetf(std::ios::fixed);
  }
  sim::print_metric_table(out, r.metrics);
  if (!o.drive.empty()) {
    const bool follow = o.drive.mode == sim::DriveMode::kFollow;
    out << "driven by the predictor (" << sim::to_string(o.drive.mode) << "): " << r.driven.size()
        << " vehicle(s), " << r.driven_steps
        << (follow ? " steps at the planned speed, " : " placed steps, ") << r.drive_refused
        << (follow ? " refused by SUMO, " : " placements refused by SUMO, ");
    if (follow) {
      out << r.drive_lane_changes << " lane changes asked, " << r.drive_off_route
          << " modes off the route (route kept); ";
    } else {
      out << r.drive_handed_back << " hand-backs to SUMO on a route's last edge; ";
    }
    out << r.drive_overlaps << " box overlaps with other vehicles (" << r.drive_overlapping_vehicles
        << " driven vehicles); " << r.collided_vehicles
        << " vehicles in collisions (SUMO removes them)\n";
    const auto motion = [](const char* who, const sim::MotionSummary& m) {
      const auto pct = [&](std::size_t n) { return 100.0 * m.share(n); };
      char buf[320];
      std::snprintf(buf, sizeof(buf),
                    "  %-9s %7.1f km  %3zu collisions (%.2f per km)  |accel| > 10 m/s2 %5.2f %%  "
                    "braking > 4.5 %5.2f %%  jerk > 8.37 m/s3 %5.2f %%  yaw rate > 0.95 %5.2f %%  "
                    "TTC < 1.5 s %5.2f %%  standing %4.1f %%  off-road %4.2f %%\n",
                    who, m.km, m.collisions, m.collisions_per_km(), pct(m.accel_over),
                    pct(m.decel_over), pct(m.jerk_over), pct(m.yaw_over), pct(m.low_ttc),
                    pct(m.standstill), pct(m.off_road));
      return std::string(buf);
    };
    const sim::DriveRealism& dr = r.drive_realism;
    out << "driving realism (share of steps):\n" << motion("driven", dr.driven);
    if (dr.undriven) out << motion("undriven", *dr.undriven);
    out << motion("SUMO's", dr.sumo);
    if (dr.undriven) {
      const auto w = [](const std::optional<double>& v, const char* unit) {
        char buf[48];
        if (v) {
          std::snprintf(buf, sizeof(buf), "%.2f %s", *v, unit);
        } else {
          std::snprintf(buf, sizeof(buf), "-");
        }
        return std::string(buf);
      };
      const sim::UndrivenComparison c = sim::compare_to_undriven(dr.driven, *dr.undriven);
      char ratio[32] = "-";
      if (c.progress_ratio) std::snprintf(ratio, sizeof(ratio), "%.3f", *c.progress_ratio);
      out << "  driven against the same vehicles undriven (the counterfactual, " << std::fixed
          << std::setprecision(1) << o.counterfactual_wall_s << " s): progress " << ratio
          << " x, speed distribution W1 " << w(c.speed_w1_mps, "m/s") << ", acceleration W1 "
          << w(c.accel_w1_mps2, "m/s2") << "\n";
      out.unsetf(std::ios::fixed);
    } else {
      out << "  (undriven: no counterfactual run"
          << (o.counterfactual_interrupted ? ", it was interrupted"
              : r.stopped                  ? ", the run was interrupted"
                                           : "")
          << ")\n";
    }
    for (const auto& id : r.never_driven) {
      err << "lgt run: note: vehicle " << id
          << " was never forecast, so it was never driven (no such id, or it did not "
             "stay long enough)\n";
    }
  }
  if (!o.events.empty()) print_events(out, o);
  if (!o.snapshot_index.empty()) {
    out << "snapshots: " << o.pictures << " pictures, index " << o.snapshot_index.string() << "\n";
  }
  if (!o.report.empty()) out << "report: " << o.report.string() << "\n";
  out << "results: " << o.dir.string() << "\n";
  if (r.stopped) {
    err << "lgt run: interrupted by " << signal_name(o.stop_signal) << " at t=" << r.sim_time_s
        << " s: the run folder holds the " << r.metrics.overall.count()
        << " forecasts graded until then (\"interrupted\": true in metrics.json)\n";
  } else if (o.counterfactual_interrupted) {
    err << "lgt run: interrupted by " << signal_name(o.stop_signal)
        << " during the counterfactual: the run folder holds all " << r.metrics.overall.count()
        << " graded forecasts, without the undriven comparison (\"interrupted_during\": "
           "\"counterfactual\" in metrics.json)\n";
  }
}

}  // namespace lgt::scenarios
