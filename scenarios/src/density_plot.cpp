// The density-sweep picture of a suite summary: minFDE6 and MR6 versus demand scale.
#include <algorithm>
#include <cmath>

#include "lgt/scenarios/plot.h"
#include "lgt/scenarios/suite.h"

namespace lgt::scenarios {

void write_density_plot(const nlohmann::json& summary, const std::string& png_path) {
  const auto& suite = summary.at("suite");
  std::vector<double> scales = suite.at("scales").get<std::vector<double>>();
  std::sort(scales.begin(), scales.end());
  std::vector<LineChart> charts(2);
  charts[0].title = "minFDE6 vs demand scale";
  charts[0].y_label = "minFDE6 (m)";
  charts[1].title = "MR6 vs demand scale";
  charts[1].y_label = "MR6";
  const char* keys[2] = {core::metric::kMinFde6.key, core::metric::kMr6.key};
  for (int c = 0; c < 2; ++c) {
    charts[c].x_label = "demand scale";
    charts[c].log_x = true;
    charts[c].x_ticks = scales;
    for (const auto& p : suite.at("predictors")) {
      Series s;
      s.label = p.get<std::string>();
      for (double x : scales) {
        const auto& by = summary.at("overall_by_scale");
        const std::string k = format_scale(x);
        const nlohmann::json v = by.contains(k) && by[k].contains(s.label)
                                     ? by[k][s.label].value(keys[c], nlohmann::json(nullptr))
                                     : nlohmann::json(nullptr);
        s.x.push_back(x);
        s.y.push_back(v.is_number() ? v.get<double>() : NAN);
      }
      charts[c].series.push_back(s);
    }
  }
  write_line_charts_png(png_path, charts);
}

}  // namespace lgt::scenarios
