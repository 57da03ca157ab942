# lgt_core: what every layer shares: errors, the plain value types (scene, forecast,
# grade), the metric names, the run folder's CSV files, and where lgt's resources (bundled
# scenarios, suites, shipped weights) are at run time.
lgt_library(core PUBLIC Eigen3::Eigen)
target_compile_definitions(lgt_core PRIVATE
  LGT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LGT_BINARY_DIR="${PROJECT_BINARY_DIR}")
