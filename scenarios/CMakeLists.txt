# lgt_scenarios: suite manifests, the process pool `lgt suite` runs on, suite summaries,
# result comparison, run reports and their charts (drawn on render's CPU canvas).
lgt_library(scenarios PUBLIC lgt::maps nlohmann_json::nlohmann_json PRIVATE lgt::render)
