// A forecast as data: what predictors produce and the scorer grades (core/forecast.h).
#pragma once

#include "lgt/core/forecast.h"

namespace lgt::sim {

using core::Forecast;
using core::kForecastStepS;
using core::kHorizonSteps;

}  // namespace lgt::sim
