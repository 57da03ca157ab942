// lgt._lgt: the Python side of lgt (pybind11). The lane graph of a SUMO network as NumPy
// arrays and the AV2 map dict, the AV2 scorer on arrays, and the closed loop with a
// Python callable as predictor. python/lgt/__init__.py is the documented surface.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "lgt/maps/av2_json.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/batch.h"
#include "lgt/predictor/factory.h"
#include "lgt/predictor/features.h"
#include "lgt/predictor/predictor.h"
#include "lgt/sim/closed_loop.h"
#include "lgt/sim/metrics.h"
#include "lgt/sim/results.h"
#include "lgt/sim/scorer.h"
#include "lgt/sim/session.h"

namespace py = pybind11;
namespace lp = lgt::predictor;

namespace {

template <typename T>
py::array_t<T> array_of(const std::vector<T>& v, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<bool> mask_of(const std::vector<std::uint8_t>& v, std::vector<py::ssize_t> shape) {
  py::array_t<bool> a(shape);
  bool* d = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) d[i] = v[i] != 0;
  return a;
}

// {"lane_ids", "sumo_lanes", "centerlines" [n, P, 2], "lane_types", "is_intersection",
//  "speed_limits", "successors", "predecessors", "left", "right"}
py::dict lane_graph(const std::string& net) {
  const lgt::maps::LaneGraph g = lgt::maps::build_lane_graph(net);
  const auto& segs = g.segments();
  const py::ssize_t n = static_cast<py::ssize_t>(segs.size());
  const py::ssize_t P = segs.empty() ? 0 : static_cast<py::ssize_t>(segs[0].centerline.size());
  py::array_t<double> centerlines({n, P, py::ssize_t(2)});
  py::array_t<double> speed({n});
  py::array_t<bool> junction({n});
  auto c = centerlines.mutable_unchecked<3>();
  py::list ids, sumo, types, succ, pred, left, right;
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& s = segs[static_cast<std::size_t>(i)];
    for (py::ssize_t p = 0; p < P; ++p) {
      c(i, p, 0) = s.centerline[static_cast<std::size_t>(p)].x();
      c(i, p, 1) = s.centerline[static_cast<std::size_t>(p)].y();
    }
    speed.mutable_at(i) = s.speed_limit_mps;
    junction.mutable_at(i) = s.is_intersection;
    ids.append(s.id);
    sumo.append(s.sumo_lane);
    types.append(lgt::maps::to_string(s.type));
    succ.append(py::cast(s.successors));
    pred.append(py::cast(s.predecessors));
    left.append(s.left ? py::cast(*s.left) : py::none());
    right.append(s.right ? py::cast(*s.right) : py::none());
  }
  py::dict d;
  d["lane_ids"] = ids;
  d["sumo_lanes"] = sumo;
  d["centerlines"] = centerlines;
  d["lane_types"] = types;
  d["is_intersection"] = junction;
  d["speed_limits"] = speed;
  d["successors"] = succ;
  d["predecessors"] = pred;
  d["left"] = left;
  d["right"] = right;
  return d;
}

std::string av2_map_json(const std::string& net) {
  return lgt::maps::to_av2_json(lgt::maps::build_lane_graph(net));
}

// modes [K, 60, 2], probabilities [K], truth [60, 2] -> the forecast's score.
lgt::sim::ForecastScore score_arrays(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& modes,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& probabilities,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& truth) {
  constexpr int H = lgt::sim::kHorizonSteps;
  if (modes.ndim() != 3 || modes.shape(1) != H || modes.shape(2) != 2 || modes.shape(0) < 1) {
    throw lgt::InputError("score: modes must be [K, 60, 2] with K >= 1");
  }
  const py::ssize_t K = modes.shape(0);
  if (probabilities.ndim() != 1 || probabilities.shape(0) != K) {
    throw lgt::InputError("score: probabilities must be [K] = [" + std::to_string(K) + "]");
  }
  if (truth.ndim() != 2 || truth.shape(0) != H || truth.shape(1) != 2) {
    throw lgt::InputError("score: truth must be [60, 2]");
  }
  std::vector<std::vector<Eigen::Vector2d>> m(static_cast<std::size_t>(K));
  std::vector<double> p(probabilities.data(), probabilities.data() + K);
  std::vector<Eigen::Vector2d> t;
  const double* md = modes.data();
  const double* td = truth.data();
  for (py::ssize_t k = 0; k < K; ++k) {
    for (int i = 0; i < H; ++i) m[k].emplace_back(md[(k * H + i) * 2], md[(k * H + i) * 2 + 1]);
  }
  for (int i = 0; i < H; ++i) t.emplace_back(td[2 * i], td[2 * i + 1]);
  for (double x : p) {
    if (!std::isfinite(x) || x < 0.0) throw lgt::InputError("score: a probability is not >= 0");
  }
  for (const double* x = md; x != md + K * H * 2; ++x) {
    if (!std::isfinite(*x)) throw lgt::InputError("score: a mode point is not finite");
  }
  for (const double* x = td; x != td + H * 2; ++x) {
    if (!std::isfinite(*x)) throw lgt::InputError("score: a truth point is not finite");
  }
  return lgt::sim::score_forecast(m, p, t);
}

// Forecasts from a Python callable: features of every target, one call with the batch as
// NumPy arrays, its (trajectories [B, K, 60, 2], scores [B, K]) back to world coordinates.
class CallablePredictor {
 public:
  explicit CallablePredictor(py::function fn) : fn_(std::move(fn)) {
    layout_.history_steps = features_.history_steps;
    layout_.lane_points = features_.lane_points;
    layout_.max_paths = features_.max_paths;
    layout_.path_points = features_.path_points;
    layout_.path_spacing_m = features_.path_spacing_m;
  }

  std::vector<lgt::sim::Forecast> operator()(const lgt::sim::SceneSnapshot& snap,
                                             const lgt::sim::History& hist,
                                             const std::vector<std::string>& targets,
                                             const lgt::maps::LaneGraph& graph) {
    std::vector<lp::SceneFeatures> feats;
    const lp::LaneSignals signals = lp::lane_signals(snap, graph);
    for (const auto& id : targets) {
      feats.push_back(lp::build_features(snap, hist, graph, id, features_, &signals));
    }
    std::vector<const lp::SceneFeatures*> ptrs;
    for (const auto& f : feats) ptrs.push_back(&f);
    const lp::FlatBatch b = lp::flatten_batch(ptrs, layout_);
    py::gil_scoped_acquire gil;
    py::dict batch;
    batch["agents"] = array_of(b.agents, {b.B, b.A, b.T, lp::kAgentFeatures});
    batch["agent_mask"] = mask_of(b.agent_mask, {b.B, b.A});
    batch["lanes"] = array_of(b.lanes, {b.B, b.L, b.P, lp::kLaneFeatures});
    batch["lane_mask"] = mask_of(b.lane_mask, {b.B, b.L});
    batch["relations"] = array_of(b.relations, {b.B, lp::kRelationKinds, b.L, b.L});
    batch["lateral"] = array_of(b.lateral, {b.B, b.L, b.L});
    batch["paths"] = array_of(b.paths, {b.B, b.M, b.N, lp::kPathFeatures});
    batch["path_info"] = array_of(b.path_info, {b.B, b.M, lp::kPathInfo});
    batch["path_mask"] = mask_of(b.path_mask, {b.B, b.M});
    batch["origin"] = array_of(b.origin, {b.B, 2});
    batch["heading"] = array_of(b.heading, {b.B});
    const py::object result = fn_(batch);
    const auto bad = [](const std::string& what) {
      throw lgt::InputError("predictor callable: " + what + " (docs/plugins.md)");
    };
    if (!py::isinstance<py::tuple>(result) || py::len(result) != 2) {
      bad("must return a tuple (trajectories, scores)");
    }
    const auto traj =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result[py::int_(0)]);
    const auto scores =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result[py::int_(1)]);
    constexpr int H = lgt::sim::kHorizonSteps;
    if (!traj || traj.ndim() != 4 || traj.shape(0) != b.B || traj.shape(1) < 1 ||
        traj.shape(2) != H || traj.shape(3) != 2) {
      bad("trajectories must be [B, K, 60, 2] with B = " + std::to_string(b.B));
    }
    const py::ssize_t K = traj.shape(1);
    if (!scores || scores.ndim() != 2 || scores.shape(0) != b.B || scores.shape(1) != K) {
      bad("scores must be [B, K] = [" + std::to_string(b.B) + ", " + std::to_string(K) + "]");
    }
    std::vector<lgt::sim::Forecast> out;
    const double* tp = traj.data();
    const double* sp = scores.data();
    for (py::ssize_t i = 0; i < b.B; ++i) {
      // softmax over K, most probable first, at most six (as for TorchScript modules)
      const double mx = *std::max_element(sp + i * K, sp + (i + 1) * K);
      std::vector<double> p(static_cast<std::size_t>(K));
      double sum = 0.0;
      for (py::ssize_t k = 0; k < K; ++k) sum += p[k] = std::exp(sp[i * K + k] - mx);
      for (auto& x : p) x /= sum;
      std::vector<std::size_t> order(p.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t x, std::size_t y) { return p[x] > p[y]; });
      if (order.size() > 6) order.resize(6);
      lgt::sim::Forecast f;
      f.vehicle_id = targets[static_cast<std::size_t>(i)];
      f.time_s = snap.time_s;
      for (const std::size_t k : order) {
        std::vector<Eigen::Vector2d> mode;
        for (int t = 0; t < H; ++t) {
          const double* q = tp + ((i * K + static_cast<py::ssize_t>(k)) * H + t) * 2;
          if (!std::isfinite(q[0]) || !std::isfinite(q[1])) bad("a trajectory point is not finite");
          mode.push_back(
              lp::to_world_frame(*ptrs[static_cast<std::size_t>(i)], Eigen::Vector2d(q[0], q[1])));
        }
        f.modes.push_back(std::move(mode));
        f.probabilities.push_back(p[k]);
      }
      if (!std::isfinite(sum)) bad("scores are not all finite");
      out.push_back(std::move(f));
    }
    return out;
  }

 private:
  py::function fn_;
  lp::FeatureOptions features_;
  lp::BatchLayout layout_;
};

// The closed loop on a scenario: metrics.json's content (without the manifest) as JSON.
std::string run(const std::string& sumocfg, py::object predictor, int seed, double scale,
                double end_s, double predict_every_s, double min_history_s) {
  lgt::sim::SessionOptions so;
  so.sumocfg = sumocfg;
  so.seed = seed;
  so.demand_scale = scale;
  so.end_s = end_s;
  const lgt::maps::LaneGraph graph =
      lgt::maps::build_lane_graph(lgt::sim::net_file_of_sumocfg(sumocfg));
  std::unique_ptr<lp::Predictor> builtin;
  std::optional<CallablePredictor> callable;
  if (py::isinstance<py::str>(predictor)) {
    // The CLI's names: cv, lane, lgt, torchscript:FILE (the last two load liblgt_torch.so,
    // found through LGT_TORCH_LIBRARY when the package is used outside the build tree).
    builtin = lp::make_predictor(predictor.cast<std::string>(), "", 1);
  } else if (py::isinstance<py::function>(predictor)) {
    callable.emplace(predictor.cast<py::function>());
  } else {
    throw lgt::InputError(
        "run: predictor must be a name ('cv', 'lane', 'lgt', 'torchscript:FILE') or a callable");
  }
  lgt::sim::LoopOptions lo;
  lo.scenario = std::filesystem::path(sumocfg).stem().string();
  lo.predict_every_s = predict_every_s;
  lo.min_history_s = min_history_s;
  lo.pipelined = false;  // the callable runs on this thread, with the GIL
  lo.lane_graph = &graph;
  const auto forecast = [&](const lgt::sim::SceneSnapshot& s, const lgt::sim::History& h,
                            const std::vector<std::string>& targets) {
    if (callable) return (*callable)(s, h, targets, graph);
    return builtin->predict({&s, &h, &graph, targets});
  };
  lgt::sim::LoopResult r;
  {
    py::gil_scoped_release release;  // SUMO steps without the GIL; the callable takes it
    lgt::sim::Session session(so);
    r = lgt::sim::run_closed_loop(session, forecast, lo);
  }
  return lgt::sim::to_json(r.metrics).dump();
}

}  // namespace

PYBIND11_MODULE(_lgt, m) {
  m.doc() = "lgt's C++ core: lane graphs, the AV2 scorer, the closed loop (see lgt/__init__.py)";
  // Translators are tried newest first: the derived InputError after its base.
  py::register_exception<lgt::Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<lgt::InputError>(m, "InputError", PyExc_ValueError);
  m.def("lane_graph", &lane_graph, py::arg("net"));
  m.def("av2_map_json", &av2_map_json, py::arg("net"));
  py::class_<lgt::sim::ForecastScore>(m, "ForecastScore")
      .def_readonly("min_ade6", &lgt::sim::ForecastScore::min_ade6)
      .def_readonly("min_fde6", &lgt::sim::ForecastScore::min_fde6)
      .def_readonly("b_min_fde6", &lgt::sim::ForecastScore::brier_min_fde6)
      .def_readonly("miss6", &lgt::sim::ForecastScore::miss6)
      .def_readonly("miss1", &lgt::sim::ForecastScore::miss1)
      .def_readonly("min_ade1", &lgt::sim::ForecastScore::min_ade1)
      .def_readonly("min_fde1", &lgt::sim::ForecastScore::min_fde1)
      .def_readonly("best_mode", &lgt::sim::ForecastScore::best_mode);
  m.def("score_forecast", &score_arrays, py::arg("modes"), py::arg("probabilities"),
        py::arg("truth"));
  py::class_<lgt::sim::MetricAccumulator>(m, "MetricAccumulator")
      .def(py::init<>())
      .def("add",
           [](lgt::sim::MetricAccumulator& a, const lgt::sim::ForecastScore& s) { a.add(s); })
      .def("summary_json", [](const lgt::sim::MetricAccumulator& a) {
        return lgt::sim::to_json(a.summary()).dump();
      });
  m.def("run", &run, py::arg("sumocfg"), py::arg("predictor"), py::arg("seed") = 42,
        py::arg("scale") = 1.0, py::arg("end_s") = -1.0, py::arg("predict_every_s") = 1.0,
        py::arg("min_history_s") = 1.0);
}
