# lgt_scenarios: one closed-loop run as a library call (run_scenario.h, behind lgt run),
# scripted events files, suite manifests, the process pool `lgt suite` runs on, suite
# summaries, result comparison, run reports and their charts (drawn on render's CPU canvas).
lgt_library(scenarios PUBLIC lgt::maps lgt::render_loop nlohmann_json::nlohmann_json
            PRIVATE lgt::render lgt::sim lgt::predictor)
