#include "lgt/core/run_files.h"

#include <charconv>
#include <cmath>
#include <functional>

#include "lgt/core/error.h"

namespace lgt::core {
namespace {

std::vector<std::string> with_xy(std::vector<std::string> leading) {
  for (int t = 1; t <= kHorizonSteps; ++t) {
    leading.push_back("x_" + std::to_string(t));
    leading.push_back("y_" + std::to_string(t));
  }
  return leading;
}

}  // namespace

std::filesystem::path unused_folder(const std::filesystem::path& parent, const std::string& base) {
  std::filesystem::path dir = parent / base;
  for (int i = 2; std::filesystem::exists(dir); ++i) {
    dir = parent / (base + "-" + std::to_string(i));
  }
  return dir;
}

const std::vector<std::string>& graded_columns() {
  static const std::vector<std::string> c = {"scenario_id", "track_id", "class", "maneuver",
                                             "min_ade6",    "min_fde6", "miss6", "brier_min_fde6",
                                             "min_ade1",    "min_fde1", "miss1", "p_best"};
  return c;
}

const std::vector<std::string>& forecast_columns() {
  static const std::vector<std::string> c = with_xy({"scenario_id", "track_id", "probability"});
  return c;
}

const std::vector<std::string>& truth_columns() {
  static const std::vector<std::string> c =
      with_xy({"scenario_id", "track_id", "class", "maneuver"});
  return c;
}

const std::vector<std::string>& tracks_columns() {
  static const std::vector<std::string> c = {"time_s",  "track_id",    "class",    "x",
                                             "y",       "heading_rad", "length_m", "width_m",
                                             "lane_id", "blinkers"};
  return c;
}

const char* blinkers_to_string(std::uint8_t blinkers) {
  static const char* const kText[] = {"", "R", "L", "LR"};
  return kText[blinkers & (kRightBlinker | kLeftBlinker)];
}

bool blinkers_from_string(std::string_view text, std::uint8_t* out) {
  for (std::uint8_t b = 0; b < 4; ++b) {
    if (text == blinkers_to_string(b)) {
      *out = b;
      return true;
    }
  }
  return false;
}

std::string csv_header_line(const std::vector<std::string>& columns) {
  std::string s;
  for (std::size_t i = 0; i < columns.size(); ++i) (s += i ? "," : "") += columns[i];
  return s + '\n';
}

void split_csv(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::size_t start = 0;
  while (true) {
    const std::size_t c = line.find(',', start);
    if (c == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return;
    }
    fields.push_back(line.substr(start, c - start));
    start = c + 1;
  }
}

double csv_number(std::string_view text, const std::string& where) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) {
    throw InputError(where + ": '" + std::string(text) + "' is not a number");
  }
  return v;
}

std::string scenario_name(const std::string& sumocfg) {
  std::string name = std::filesystem::path(sumocfg).filename().string();
  const std::string ext = ".sumocfg";
  if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0) {
    name.resize(name.size() - ext.size());
  }
  return name;
}

double scenario_time(std::string_view scenario_id) {
  const auto at = scenario_id.rfind('@');
  if (at == std::string_view::npos) return NAN;
  double t = NAN;
  const char* end = scenario_id.data() + scenario_id.size();
  const auto r = std::from_chars(scenario_id.data() + at + 1, end, t);
  return r.ec == std::errc() && r.ptr == end ? t : NAN;
}

CsvReader::CsvReader(std::filesystem::path file, const std::vector<std::string>& columns,
                     Header match, const std::string& missing)
    : file_(std::move(file)), in_(file_) {
  if (!in_) throw InputError(file_.string() + ": " + missing);
  if (!std::getline(in_, line_)) throw InputError(file_.string() + ": empty file (no header)");
  line_number_ = 1;
  std::vector<std::string_view> cols;
  split_csv(line_, cols);
  header_.assign(cols.begin(), cols.end());
  const auto hint = [&] {
    return " (the first line must be the header " + columns[0] +
           (columns.size() > 1 ? "," + columns[1] : std::string()) + ",...; docs/formats.md)";
  };
  if (match == Header::kNamed) {
    for (const auto& want : columns) {
      bool found = false;
      for (const auto& have : header_) found = found || have == want;
      if (!found) throw InputError(file_.string() + ":1: no column '" + want + "'" + hint());
    }
    return;
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i >= header_.size() || header_[i] != columns[i]) {
      throw InputError(file_.string() + ":1: header column " + std::to_string(i + 1) + " is '" +
                       (i < header_.size() ? header_[i] : std::string()) + "', expected '" +
                       columns[i] + "'" + hint());
    }
  }
  if (match == Header::kExact && header_.size() != columns.size()) {
    throw InputError(file_.string() + ":1: header has " + std::to_string(header_.size()) +
                     " columns, expected " + std::to_string(columns.size()));
  }
}

bool CsvReader::next() {
  while (std::getline(in_, line_)) {
    ++line_number_;
    split_ = false;
    if (!line_.empty() && line_ != "\r") return true;
  }
  return false;
}

const std::vector<std::string_view>& CsvReader::fields() {
  if (!split_) {
    split_csv(line_, fields_);
    split_ = true;
  }
  return fields_;
}

std::string CsvReader::where() const { return file_.string() + ":" + std::to_string(line_number_); }

std::size_t CsvReader::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  throw InputError(file_.string() + ":1: no column '" + name + "'");
}

double CsvReader::number(std::size_t field) {
  const auto& f = fields();
  if (field >= f.size()) {
    throw InputError(where() + ": no field " + std::to_string(field + 1) + " (the row has " +
                     std::to_string(f.size()) + ")");
  }
  return csv_number(f[field], where());
}

void CsvReader::expect_fields(std::size_t n) {
  const std::size_t have = fields().size();
  if (have != n) {
    throw InputError(where() + ": expected " + std::to_string(n) + " columns, found " +
                     std::to_string(have));
  }
}

void for_each_graded_row(const std::filesystem::path& file,
                         const std::function<void(const GradedRow&)>& visit) {
  // By name: a later lgt may add columns.
  CsvReader in(file, graded_columns(), CsvReader::Header::kNamed);
  std::vector<std::size_t> col;
  for (const auto& name : graded_columns()) col.push_back(in.column(name));
  const auto flag = [&](std::size_t i) {
    const std::string_view f = in.fields()[col[i]];
    if (f != "0" && f != "1") {
      throw InputError(in.where() + ": " + graded_columns()[i] + " '" + std::string(f) +
                       "' is not 0 or 1");
    }
    return f == "1";
  };
  GradedRow r;
  while (in.next()) {
    in.expect_fields(in.header_size());
    const auto& f = in.fields();
    r.scenario_id.assign(f[col[0]]);
    r.track_id.assign(f[col[1]]);
    if (!agent_class_from_string(f[col[2]], &r.cls)) {
      throw InputError(in.where() + ": unknown class '" + std::string(f[col[2]]) + "'");
    }
    r.maneuver.assign(f[col[3]]);
    r.t0_s = scenario_time(r.scenario_id);
    if (!std::isfinite(r.t0_s)) {
      throw InputError(in.where() + ": scenario id '" + r.scenario_id + "' has no @<t0>");
    }
    ForecastScore& s = r.score;
    s.min_ade6 = in.number(col[4]);
    s.min_fde6 = in.number(col[5]);
    s.miss6 = flag(6);
    s.brier_min_fde6 = in.number(col[7]);
    s.min_ade1 = in.number(col[8]);
    s.min_fde1 = in.number(col[9]);
    s.miss1 = flag(10);
    s.p_best = in.number(col[11]);
    visit(r);
  }
}

std::vector<GradedRow> read_graded_csv(const std::filesystem::path& file) {
  std::vector<GradedRow> rows;
  for_each_graded_row(file, [&](const GradedRow& r) { rows.push_back(r); });
  return rows;
}

}  // namespace lgt::core
