# lgt_scenarios: suite manifests, the process pool `lgt suite` runs on, suite summaries,
# result comparison and the density plot (libpng).
lgt_library(scenarios PUBLIC lgt::maps nlohmann_json::nlohmann_json PRIVATE PNG::PNG)
