lgt_library(scenarios PUBLIC lgt::maps)
