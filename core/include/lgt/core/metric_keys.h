// The forecast metrics by name, in one place: the key in metrics.json, summary.json,
// eval JSON and graded.csv, the label of every printed and markdown table, the unit.
// Lower is better for all of them (AV2 definitions: sim/metrics.h).
#pragma once

#include <array>

namespace lgt::core {

struct MetricKey {
  const char* key;        // "min_fde6"
  const char* label;      // "minFDE6"
  const char* unit = "";  // "m", or "" for a share
};

namespace metric {
inline constexpr MetricKey kBMinFde6{"b_min_fde6", "b-minFDE6", "m"};
inline constexpr MetricKey kMinAde6{"min_ade6", "minADE6", "m"};
inline constexpr MetricKey kMinFde6{"min_fde6", "minFDE6", "m"};
inline constexpr MetricKey kMr6{"mr6", "MR6", ""};
inline constexpr MetricKey kMinAde1{"min_ade1", "minADE1", "m"};
inline constexpr MetricKey kMinFde1{"min_fde1", "minFDE1", "m"};
inline constexpr MetricKey kMr1{"mr1", "MR1", ""};
// In the order of every table: the paper's Table I columns.
inline constexpr std::array<MetricKey, 7> kForecast = {kBMinFde6, kMinAde6, kMinFde6, kMr6,
                                                       kMinAde1,  kMinFde1, kMr1};
}  // namespace metric

}  // namespace lgt::core
