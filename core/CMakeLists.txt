# lgt_core: what every layer shares. For now the one place that knows where lgt's
# resources (bundled scenarios, suites, shipped weights) are at run time.
lgt_library(core)
target_compile_definitions(lgt_core PRIVATE
  LGT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LGT_BINARY_DIR="${PROJECT_BINARY_DIR}")
