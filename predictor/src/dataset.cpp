// Dataset shards (binary, versioned) and the per-step sample collector.
#include "lgt/predictor/dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "binary_io.h"
#include "lgt/core/progress.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/maps/summary.h"
#include "lgt/predictor/lgt_options.h"
#include "lgt/sim/session.h"

namespace lgt::predictor {
namespace {

constexpr char kMagic[8] = {'L', 'G', 'T', 'D', 'S', 'H', 'R', 'D'};
constexpr char kEndMagic[8] = {'L', 'G', 'T', 'D', 'S', 'E', 'N', 'D'};

using internal::fnv1a;
using internal::put;
using internal::put_array;

// Bounds-checked reader over one buffer; errors name the file and the byte offset.
struct Reader {
  const char* data;
  std::size_t size, pos = 0;
  const std::string& path;
  std::size_t base = 0;  // file offset of data[0]
  std::uint32_t version = kShardVersion;
  void need(std::size_t n, const char* what) const {
    if (size - pos < n) {
      throw InputError("dataset shard " + path + ": truncated (" + what + " at byte " +
                       std::to_string(base + pos) + ")");
    }
  }
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <typename T>
  void get_array(std::vector<T>& v, std::size_t n, const char* what) {
    if (n > size) need(n, what);
    need(n * sizeof(T), what);
    v.resize(n);
    std::memcpy(v.data(), data + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint32_t>(what);
    need(n, what);
    std::string s(data + pos, n);
    pos += n;
    return s;
  }
};

nlohmann::json meta_to_json(const SampleMeta& m) {
  return {{"scenario", m.scenario},
          {"net_file", m.net_file},
          {"seed", m.seed},
          {"scale", m.scale},
          {"time_s", m.time_s},
          {"vehicle_id", m.vehicle_id},
          {"cls", static_cast<int>(m.cls)},
          {"lane_id", m.lane_id},
          {"road_id", m.road_id},
          {"lane_pos_m", m.lane_pos_m},
          {"lane_index", m.lane_index},
          {"speed_mps", m.speed_mps},
          {"length_m", m.length_m},
          {"width_m", m.width_m}};
}

SampleMeta meta_from_json(const nlohmann::json& j) {
  SampleMeta m;
  m.scenario = j.at("scenario").get<std::string>();
  m.net_file = j.at("net_file").get<std::string>();
  m.seed = j.at("seed").get<int>();
  m.scale = j.at("scale").get<double>();
  m.time_s = j.at("time_s").get<double>();
  m.vehicle_id = j.at("vehicle_id").get<std::string>();
  m.cls = static_cast<sim::AgentClass>(j.at("cls").get<int>());
  m.lane_id = j.at("lane_id").get<std::string>();
  m.road_id = j.at("road_id").get<std::string>();
  m.lane_pos_m = j.at("lane_pos_m").get<double>();
  m.lane_index = j.at("lane_index").get<int>();
  m.speed_mps = j.at("speed_mps").get<double>();
  m.length_m = j.at("length_m").get<double>();
  m.width_m = j.at("width_m").get<double>();
  return m;
}

std::string encode_record(const Sample& s) {
  const SceneFeatures& f = s.features;
  f.validate();
  std::string r;
  const std::string meta = meta_to_json(s.meta).dump();
  put<std::uint32_t>(r, static_cast<std::uint32_t>(meta.size()));
  r += meta;
  put<double>(r, f.origin_m.x());
  put<double>(r, f.origin_m.y());
  put<double>(r, f.heading_rad);
  put<std::int32_t>(r, f.num_agents);
  put<std::int32_t>(r, f.history_steps);
  put<std::int32_t>(r, f.num_lanes);
  put<std::int32_t>(r, f.lane_points);
  put<std::int32_t>(r, s.horizon_steps());
  put_array(r, f.agents);
  put_array(r, f.lanes);
  put_array(r, f.lane_ids);
  // Relation matrices are sparse: (kind, i, j, value) for the non-zero entries.
  const int L = f.num_lanes;
  std::uint32_t n_rel = 0;
  for (float v : f.relations) n_rel += v != 0.0f;
  put<std::uint32_t>(r, n_rel);
  for (int k = 0; k < kRelationKinds; ++k) {
    for (int i = 0; i < L; ++i) {
      for (int j = 0; j < L; ++j) {
        const float v = f.relation(k, i, j);
        if (v == 0.0f) continue;
        put<std::uint16_t>(r, static_cast<std::uint16_t>(k));
        put<std::uint16_t>(r, static_cast<std::uint16_t>(i));
        put<std::uint16_t>(r, static_cast<std::uint16_t>(j));
        put<float>(r, v);
      }
    }
  }
  std::uint32_t n_lat = 0;
  for (auto m : f.lateral) n_lat += m >= 0;
  put<std::uint32_t>(r, n_lat);
  for (int i = 0; i < L; ++i) {
    for (int j = 0; j < L; ++j) {
      const auto m = f.lateral[std::size_t(i) * L + j];
      if (m < 0) continue;
      put<std::uint16_t>(r, static_cast<std::uint16_t>(i));
      put<std::uint16_t>(r, static_cast<std::uint16_t>(j));
      put<std::int8_t>(r, m);
    }
  }
  put_array(r, s.future);
  // Version 2: the lane decoder's candidate paths.
  put<std::uint32_t>(r, static_cast<std::uint32_t>(f.num_paths));
  put<std::uint32_t>(r, static_cast<std::uint32_t>(f.num_paths > 0 ? f.path_points : 0));
  put<float>(r, static_cast<float>(f.path_spacing_m));
  put_array(r, f.paths);
  put_array(r, f.path_info);
  return r;
}

Sample decode_record(Reader& rd) {
  Sample s;
  try {
    s.meta = meta_from_json(nlohmann::json::parse(rd.get_string("sample metadata")));
  } catch (const nlohmann::json::exception& e) {
    throw InputError("dataset shard " + rd.path + ": bad sample metadata: " + e.what());
  }
  SceneFeatures& f = s.features;
  f.origin_m.x() = rd.get<double>("origin");
  f.origin_m.y() = rd.get<double>("origin");
  f.heading_rad = rd.get<double>("heading");
  f.num_agents = rd.get<std::int32_t>("counts");
  f.history_steps = rd.get<std::int32_t>("counts");
  f.num_lanes = rd.get<std::int32_t>("counts");
  f.lane_points = rd.get<std::int32_t>("counts");
  const int horizon = rd.get<std::int32_t>("counts");
  if (f.num_agents < 1 || f.num_agents > 4096 || f.history_steps < 1 || f.history_steps > 1000 ||
      f.num_lanes < 0 || f.num_lanes > 4096 || f.lane_points < 0 || f.lane_points > 1000 ||
      horizon < 1 || horizon > 1000) {
    throw InputError("dataset shard " + rd.path +
                     ": corrupted record (implausible counts at byte " +
                     std::to_string(rd.base + rd.pos) + ")");
  }
  const int L = f.num_lanes;
  rd.get_array(f.agents, std::size_t(f.num_agents) * f.history_steps * kAgentFeatures, "agents");
  rd.get_array(f.lanes, std::size_t(L) * f.lane_points * kLaneFeatures, "lanes");
  rd.get_array(f.lane_ids, std::size_t(L), "lane ids");
  f.relations.assign(std::size_t(kRelationKinds) * L * L, 0.0f);
  const auto n_rel = rd.get<std::uint32_t>("relations");
  for (std::uint32_t e = 0; e < n_rel; ++e) {
    const auto k = rd.get<std::uint16_t>("relations");
    const auto i = rd.get<std::uint16_t>("relations");
    const auto j = rd.get<std::uint16_t>("relations");
    const auto v = rd.get<float>("relations");
    if (k >= kRelationKinds || i >= L || j >= L) {
      throw InputError("dataset shard " + rd.path + ": corrupted relation entry");
    }
    f.relations[(std::size_t(k) * L + i) * L + j] = v;
  }
  f.lateral.assign(std::size_t(L) * L, static_cast<std::int8_t>(-1));
  const auto n_lat = rd.get<std::uint32_t>("lateral types");
  for (std::uint32_t e = 0; e < n_lat; ++e) {
    const auto i = rd.get<std::uint16_t>("lateral types");
    const auto j = rd.get<std::uint16_t>("lateral types");
    const auto m = rd.get<std::int8_t>("lateral types");
    if (i >= L || j >= L || m < 0 || m >= maps::kNumLaneMarks) {
      throw InputError("dataset shard " + rd.path + ": corrupted lateral entry");
    }
    f.lateral[std::size_t(i) * L + j] = m;
  }
  rd.get_array(s.future, std::size_t(horizon) * 2, "future");
  {
    f.num_paths = static_cast<int>(rd.get<std::uint32_t>("paths"));
    f.path_points = static_cast<int>(rd.get<std::uint32_t>("paths"));
    f.path_spacing_m = rd.get<float>("paths");
    if (f.num_paths > 64 || f.path_points > 4096 || (f.num_paths > 0 && f.path_points < 2)) {
      throw InputError("dataset shard " + rd.path +
                       ": corrupted record (implausible path counts at byte " +
                       std::to_string(rd.base + rd.pos) + ")");
    }
    rd.get_array(f.paths, std::size_t(f.num_paths) * f.path_points * kPathFeatures, "paths");
    if (rd.version >= 8) {
      rd.get_array(f.path_info, std::size_t(f.num_paths) * kPathInfo, "path info");
    } else {
      // Version 7 has no yield distance (read as none on the path), version 6 no path ends (read as
      // lanes that go on) and no length (the sample's), version 5 no traffic ahead either (read as
      // empty bins), version 4 no room (read as no bound), version 3 neither the turn signals (read
      // as off).
      const int old_count = rd.version >= 7   ? PathInfo::kYieldM
                            : rd.version >= 6 ? PathInfo::kEndM
                            : rd.version >= 5 ? PathInfo::kAheadFirst
                            : rd.version >= 4 ? PathInfo::kRoomLeft
                                              : PathInfo::kBlinkLeft;
      std::vector<float> old;
      rd.get_array(old, std::size_t(f.num_paths) * old_count, "path info");
      f.path_info.assign(std::size_t(f.num_paths) * kPathInfo, 0.0f);
      for (int m = 0; m < f.num_paths; ++m) {
        float* dst = f.path_info.data() + std::ptrdiff_t(m) * kPathInfo;
        std::copy_n(old.begin() + std::ptrdiff_t(m) * old_count, old_count, dst);
        if (rd.version < 5) {
          dst[PathInfo::kRoomLeft] = kUnboundedRoomM;
          dst[PathInfo::kRoomRight] = kUnboundedRoomM;
        }
        if (rd.version < 6) {
          for (int k = 0; k < kAheadBins; ++k) {
            dst[PathInfo::kAheadFirst + 2 * k + 1] = kNoTrafficSpeedMps;
          }
        }
        if (rd.version < 7) {
          dst[PathInfo::kEndM] = kNoEndM;
          dst[PathInfo::kLengthM] = static_cast<float>(std::max(0.0, s.meta.length_m));
        }
        dst[PathInfo::kYieldM] = static_cast<float>(f.path_points * f.path_spacing_m);
      }
    }
  }
  return s;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("dataset shard " + path + ": cannot open");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

ShardInfo parse_header(Reader& rd) {
  rd.need(sizeof(kMagic), "magic");
  if (std::memcmp(rd.data, kMagic, sizeof(kMagic)) != 0) {
    throw InputError("dataset shard " + rd.path + ": not an lgt dataset shard (bad magic)");
  }
  rd.pos = sizeof(kMagic);
  ShardInfo info;
  info.version = rd.get<std::uint32_t>("version");
  rd.version = info.version;
  if (info.version < kOldestShardVersion) {
    throw InputError("dataset shard " + rd.path + ": format version " +
                     std::to_string(info.version) + " has no traffic-light and leader features (" +
                     "this build reads versions " + std::to_string(kOldestShardVersion) + " to " +
                     std::to_string(kShardVersion) + "): collect it again with lgt collect");
  }
  if (info.version > kShardVersion) {
    throw InputError("dataset shard " + rd.path + ": format version " +
                     std::to_string(info.version) + ", this build reads version " +
                     std::to_string(kShardVersion));
  }
  info.header_json = rd.get_string("header");
  try {
    const auto j = nlohmann::json::parse(info.header_json);
    info.split = j.at("split").get<std::string>();
    info.features = feature_options_from_json(j.at("feature_options").dump());
    info.horizon_steps = j.at("horizon_steps").get<int>();
    info.count = j.at("count").get<std::size_t>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError("dataset shard " + rd.path + ": bad header: " + e.what());
  }
  return info;
}

}  // namespace

void write_shard(const std::string& path, const std::vector<Sample>& samples,
                 const FeatureOptions& features, const std::string& split) {
  nlohmann::json h;
  h["format"] = "lgt-dataset-shard";
  h["version"] = kShardVersion;
  h["split"] = split;
  h["feature_options"] = nlohmann::json::parse(to_json_string(features));
  h["horizon_steps"] = samples.empty() ? 60 : samples.front().horizon_steps();
  h["count"] = samples.size();
  AtomicFile file(path);
  std::ostream& out = file.stream();
  std::string head(kMagic, sizeof(kMagic));
  put<std::uint32_t>(head, kShardVersion);
  const std::string hs = h.dump();
  put<std::uint32_t>(head, static_cast<std::uint32_t>(hs.size()));
  head += hs;
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  for (const auto& s : samples) {
    const std::string rec = encode_record(s);
    std::string frame;
    put<std::uint32_t>(frame, static_cast<std::uint32_t>(rec.size()));
    out.write(frame.data(), 4);
    out.write(rec.data(), static_cast<std::streamsize>(rec.size()));
    std::string sum;
    put<std::uint64_t>(sum, fnv1a(rec.data(), rec.size()));
    out.write(sum.data(), 8);
  }
  std::string tail(kEndMagic, sizeof(kEndMagic));
  put<std::uint64_t>(tail, samples.size());
  out.write(tail.data(), static_cast<std::streamsize>(tail.size()));
  file.commit();
}

ShardInfo read_shard_info(const std::string& path) {
  // The header sits in the first few KB.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("dataset shard " + path + ": cannot open");
  std::string buf(65536, '\0');
  in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
  buf.resize(static_cast<std::size_t>(in.gcount()));
  Reader rd{buf.data(), buf.size(), 0, path};
  return parse_header(rd);
}

std::vector<Sample> read_shard(const std::string& path, ShardInfo* info_out) {
  const std::string data = read_all(path);
  Reader rd{data.data(), data.size(), 0, path};
  ShardInfo info = parse_header(rd);
  std::vector<Sample> out;
  out.reserve(info.count);
  for (std::size_t n = 0; n < info.count; ++n) {
    const auto len = rd.get<std::uint32_t>("record length");
    rd.need(std::size_t(len) + 8, "record");
    const char* rec = data.data() + rd.pos;
    std::uint64_t sum;
    std::memcpy(&sum, rec + len, 8);
    if (sum != fnv1a(rec, len)) {
      throw InputError("dataset shard " + path + ": record " + std::to_string(n) +
                       " is corrupted (checksum mismatch at byte " + std::to_string(rd.pos) + ")");
    }
    Reader sub{rec, len, 0, path, rd.pos, info.version};
    out.push_back(decode_record(sub));
    if (sub.pos != len) {
      throw InputError("dataset shard " + path + ": record " + std::to_string(n) +
                       " has trailing bytes");
    }
    rd.pos += std::size_t(len) + 8;
  }
  rd.need(sizeof(kEndMagic) + 8, "end marker");
  if (std::memcmp(data.data() + rd.pos, kEndMagic, sizeof(kEndMagic)) != 0) {
    throw InputError("dataset shard " + path + ": missing end marker (truncated or corrupted)");
  }
  rd.pos += sizeof(kEndMagic);
  if (rd.get<std::uint64_t>("end count") != info.count) {
    throw InputError("dataset shard " + path + ": record count disagrees with the end marker");
  }
  if (info_out != nullptr) *info_out = info;
  return out;
}

std::vector<std::string> find_shards(const std::string& file_or_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  std::error_code ec;
  if (fs::is_regular_file(file_or_dir, ec)) return {file_or_dir};
  if (!fs::is_directory(file_or_dir, ec)) {
    throw InputError(file_or_dir + ": no such dataset shard or directory");
  }
  for (const auto& e : fs::recursive_directory_iterator(file_or_dir)) {
    if (e.is_regular_file() && e.path().extension() == kShardExtension) {
      out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) {
    throw InputError(file_or_dir + ": no *" + std::string(kShardExtension) + " shards");
  }
  return out;
}

// ---- collector -----------------------------------------------------------------------

SampleCollector::SampleCollector(const maps::LaneGraph& graph, SampleMeta base,
                                 CollectorOptions options)
    : graph_(graph),
      base_(std::move(base)),
      options_(options),
      history_(options.history_capacity) {}

void SampleCollector::push(const sim::SceneSnapshot& snap) {
  history_.push(snap);
  std::unordered_map<std::string, const sim::VehicleState*> present;
  for (const auto& v : snap.vehicles) present.emplace(v.id, &v);
  std::unordered_map<std::string, bool> jumped;
  for (const auto& id : snap.teleported) jumped[id] = true;
  for (const auto& id : snap.collided) jumped[id] = true;

  // Extend pending futures; drop the ones whose vehicle vanished or jumped.
  std::vector<Sample> still;
  still.reserve(pending_.size());
  for (auto& s : pending_) {
    const auto it = present.find(s.meta.vehicle_id);
    if (it == present.end() || jumped.count(s.meta.vehicle_id) != 0) {
      ++dropped_;
      continue;
    }
    const Eigen::Vector2d p = to_target_frame(s.features, it->second->center_m);
    s.future.push_back(static_cast<float>(p.x()));
    s.future.push_back(static_cast<float>(p.y()));
    if (s.horizon_steps() >= options_.horizon_steps) {
      done_.push_back(std::move(s));
      ++emitted_;
    } else {
      still.push_back(std::move(s));
    }
  }
  pending_ = std::move(still);

  // A sampling tick: every vehicle with enough history starts a new sample.
  const long tick = std::lround(snap.time_s / options_.sample_period_s);
  if (std::abs(snap.time_s - tick * options_.sample_period_s) > 1e-6 || tick == last_tick_) return;
  last_tick_ = tick;
  const LaneSignals signals = lane_signals(snap, graph_);
  for (const auto& v : snap.vehicles) {
    if (jumped.count(v.id) != 0) continue;
    if (static_cast<int>(history_.of(v.id).size()) < options_.min_history_steps) continue;
    Sample s;
    s.meta = base_;
    s.meta.time_s = snap.time_s;
    s.meta.vehicle_id = v.id;
    s.meta.cls = v.cls;
    s.meta.lane_id = v.lane_id;
    s.meta.road_id = v.road_id;
    s.meta.lane_pos_m = v.lane_pos_m;
    s.meta.lane_index = v.lane_index;
    s.meta.speed_mps = v.speed_mps;
    s.meta.length_m = v.length_m;
    s.meta.width_m = v.width_m;
    s.features = build_features(snap, history_, graph_, v.id, options_.features, &signals);
    s.future.reserve(std::size_t(options_.horizon_steps) * 2);
    pending_.push_back(std::move(s));
  }
}

std::vector<Sample> SampleCollector::take_completed() {
  std::vector<Sample> out = std::move(done_);
  done_.clear();
  return out;
}

// ---- reconstruction ------------------------------------------------------------------

std::vector<Eigen::Vector2d> truth_world(const Sample& s) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(s.future.size() / 2);
  for (std::size_t i = 0; i + 1 < s.future.size(); i += 2) {
    out.push_back(to_world_frame(s.features, Eigen::Vector2d(s.future[i], s.future[i + 1])));
  }
  return out;
}

ReconstructedScene reconstruct_scene(const Sample& s) {
  const SceneFeatures& f = s.features;
  const int T = f.history_steps;
  const double step = 0.1;
  const double c = std::cos(f.heading_rad), sn = std::sin(f.heading_rad);
  const auto rot = [&](double x, double y) {
    return Eigen::Vector2d(c * x - sn * y, sn * x + c * y);
  };
  ReconstructedScene out{sim::SceneSnapshot{}, sim::History(static_cast<std::size_t>(T)), {}};
  const auto state = [&](int a, int t) {
    sim::VehicleState v;
    v.id = a == 0 ? s.meta.vehicle_id : "n" + std::to_string(a);
    v.cls = static_cast<sim::AgentClass>(static_cast<int>(f.agent(a, t, AgentFeature::kType)));
    v.center_m = to_world_frame(
        f, Eigen::Vector2d(f.agent(a, t, AgentFeature::kX), f.agent(a, t, AgentFeature::kY)));
    v.heading_rad = f.agent(a, t, AgentFeature::kHeading) + f.heading_rad;
    v.velocity_mps = rot(f.agent(a, t, AgentFeature::kVx), f.agent(a, t, AgentFeature::kVy));
    v.speed_mps = v.velocity_mps.norm();
    return v;
  };
  for (int t = 0; t < T; ++t) {
    sim::SceneSnapshot snap;
    snap.time_s = s.meta.time_s - (T - 1 - t) * step;
    snap.step = t;
    for (int a = 0; a < f.num_agents; ++a) {
      if (f.agent(a, t, AgentFeature::kObserved) < 0.5f) continue;
      auto v = state(a, t);
      if (a == 0) {
        v.cls = s.meta.cls;
        v.length_m = s.meta.length_m;
        v.width_m = s.meta.width_m;
        if (t == T - 1) {
          v.lane_id = s.meta.lane_id;
          v.road_id = s.meta.road_id;
          v.lane_pos_m = s.meta.lane_pos_m;
          v.lane_index = s.meta.lane_index;
          v.speed_mps = s.meta.speed_mps;
        }
      }
      snap.vehicles.push_back(std::move(v));
    }
    out.history.push(snap);
    if (t == T - 1) out.snapshot = std::move(snap);
  }
  out.truth_world = truth_world(s);
  return out;
}

bool keep_sample(const Sample& s, double fraction) {
  if (fraction >= 1.0) return true;
  const std::string key = s.meta.scenario + "|" + std::to_string(s.meta.seed) + "|" +
                          std::to_string(s.meta.scale) + "|" + std::to_string(s.meta.time_s) + "|" +
                          s.meta.vehicle_id;
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, then a murmur finaliser
  for (unsigned char c : key) {
    h ^= c;
    h *= 1099511628211ull;
  }
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) / 9007199254740992.0 < fraction;
}

std::vector<Sample> load_shards(const std::vector<std::string>& paths, const ShardLoadOptions& o,
                                FeatureOptions* features) {
  if (!(o.fraction > 0.0) || o.fraction > 1.0) {
    throw InputError("train: --keep-fraction must be in (0, 1]");
  }
  std::vector<Sample> out;
  bool first = true;
  for (const auto& p : paths) {
    for (const auto& shard : find_shards(p)) {
      if (o.stop != nullptr && o.stop->load() != 0) return out;  // a signal: the caller stops
      ShardInfo info;
      auto samples = read_shard(shard, &info);
      const std::string fo = to_json_string(info.features);
      if (first && features != nullptr) *features = info.features;
      if (features != nullptr && fo != to_json_string(*features)) {
        throw InputError(shard + ": built with other feature options than the first shard (" + fo +
                         ")");
      }
      first = false;
      double f = o.fraction;
      if (o.per_shard > 0 && !samples.empty()) {
        f = std::min(f, static_cast<double>(o.per_shard) / static_cast<double>(samples.size()));
      }
      for (auto& s : samples) {
        if (o.max_samples > 0 && out.size() >= o.max_samples) break;
        if (keep_sample(s, f)) out.push_back(std::move(s));
      }
      std::fprintf(stderr, "train: %s %s: %zu samples (total %zu)\n", o.what, shard.c_str(),
                   samples.size(), out.size());
    }
  }
  return out;
}

CollectRunResult collect_run(const CollectRunOptions& o) {
  sim::SessionOptions so;
  so.sumocfg = o.sumocfg;
  so.seed = o.seed;
  so.demand_scale = o.scale;
  so.end_s = o.end_s;
  sim::Session session(so);
  const maps::LaneGraph graph = maps::build_lane_graph(session.net_file());
  if (const std::string note = maps::junction_lane_note(graph, session.net_file()); !note.empty()) {
    std::fprintf(stderr, "collect: note: %s\n", note.c_str());
  }
  SampleMeta base;
  base.scenario = o.scenario;
  base.net_file = session.net_file();
  base.seed = o.seed;
  base.scale = o.scale;
  SampleCollector collector(graph, base, o.collector);
  CollectRunResult r;
  core::Progress progress(o.progress);
  char scale[32];
  std::snprintf(scale, sizeof(scale), "%g", o.scale);
  while (!session.finished()) {
    const sim::SceneSnapshot& snap = session.step();
    collector.push(snap);
    for (auto& s : collector.take_completed()) r.samples.push_back(std::move(s));
    char line[256];
    std::snprintf(line, sizeof(line),
                  "%s s%d x%s [%s]: t=%.0f s, %zu vehicles, %zu samples, %zu dropped",
                  o.scenario.c_str(), o.seed, scale, o.label.c_str(), snap.time_s,
                  snap.vehicles.size(), r.samples.size(), collector.dropped());
    progress.update(o.end_s > 0 ? std::min(1.0, snap.time_s / o.end_s) : -1.0, line);
  }
  progress.done();
  r.dropped = collector.dropped();
  return r;
}

}  // namespace lgt::predictor
