// The CSV files of a run folder (docs/formats.md) in one place: their columns, the one way
// they are split and their numbers parsed, a reader that checks the header and names
// file:line in every error, and graded.csv read back into its value type. sim writes and
// scores these files, render draws from them, scenarios reports them.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lgt/core/forecast.h"
#include "lgt/core/scene.h"

namespace lgt::core {

// parent / base, or parent / "<base>-2", "<base>-3" ... the first that does not exist yet
// (the default names of run and suite folders).
std::filesystem::path unused_folder(const std::filesystem::path& parent, const std::string& base);

// Columns, in file order. forecasts.csv and truth.csv end in x_1,y_1,...,x_60,y_60.
const std::vector<std::string>& graded_columns();    // scenario_id,track_id,class,maneuver,...
const std::vector<std::string>& forecast_columns();  // scenario_id,track_id,probability,x_1,...
const std::vector<std::string>& truth_columns();     // scenario_id,track_id,class,maneuver,x_1,...
const std::vector<std::string>& tracks_columns();    // time_s,track_id,class,x,y,...,blinkers
// The first nine tracks columns (up to lane_id): tracks.csv written before the blinkers.
inline constexpr std::size_t kTracksColumnsBeforeBlinkers = 9;
// A vehicle's blinkers as tracks.csv spells them ("", "L", "R", "LR") and back; false (and
// *out untouched) for any other text.
const char* blinkers_to_string(std::uint8_t blinkers);
bool blinkers_from_string(std::string_view text, std::uint8_t* out);
// The header line of a file: its columns joined by commas, with the newline.
std::string csv_header_line(const std::vector<std::string>& columns);

// lgt's CSV has no quoting: SUMO ids hold no commas, quotes or blanks. Fields are views
// into `line`; a trailing '\r' is dropped.
void split_csv(std::string_view line, std::vector<std::string_view>& fields);
// A finite number, all of `text`; else InputError "<where>: '<text>' is not a number".
double csv_number(std::string_view text, const std::string& where);
// A scenario's name: "default" for ".../default/default.sumocfg" (the file name without
// .sumocfg), as run folders, scenario ids and suite summaries spell it.
std::string scenario_name(const std::string& sumocfg);
// t0 of a scenario id "<scenario>@<t0>", or NaN when it has none.
double scenario_time(std::string_view scenario_id);

// Reads a CSV file row by row after checking its header (line 1: a file without one would
// silently lose its first row). Every error is an InputError naming file:line.
class CsvReader {
 public:
  enum class Header {
    kExact,   // exactly the expected columns
    kPrefix,  // the expected columns first, any after them
    kNamed,   // every expected column somewhere (column(name) finds it)
  };
  // `missing` is said after "<file>: " when the file does not exist (default "cannot open").
  CsvReader(std::filesystem::path file, const std::vector<std::string>& columns,
            Header match = Header::kExact, const std::string& missing = "cannot open");
  // The next non-empty line; false at the end. fields() splits it on first use, so a
  // caller that filters on line() does not pay for splitting what it skips.
  bool next();
  const std::string& line() const { return line_; }
  const std::vector<std::string_view>& fields();
  std::size_t line_number() const { return line_number_; }
  std::string where() const;  // "<file>:<line>"
  // The index of a column of the header (kNamed readers; the others know their order).
  std::size_t column(const std::string& name) const;
  std::size_t header_size() const { return header_.size(); }
  double number(std::size_t field);
  // Throws unless the row has exactly `n` fields.
  void expect_fields(std::size_t n);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::string line_;
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;
  bool split_ = false;
  std::size_t line_number_ = 0;
};

// One row of graded.csv.
struct GradedRow {
  std::string scenario_id, track_id;
  AgentClass cls = AgentClass::kOther;
  std::string maneuver;
  double t0_s = 0.0;    // from the scenario id
  ForecastScore score;  // best_mode is not in the file: -1
};
// Every row of a graded.csv, in file order.
std::vector<GradedRow> read_graded_csv(const std::filesystem::path& file);
// The same rows one at a time, without holding the file (a long run's graded.csv holds
// millions): `visit` gets each row, valid only during the call.
void for_each_graded_row(const std::filesystem::path& file,
                         const std::function<void(const GradedRow&)>& visit);

}  // namespace lgt::core
