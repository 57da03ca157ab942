lgt_library(sim PUBLIC lgt::maps nlohmann_json::nlohmann_json PRIVATE SUMO::libsumo pugixml::pugixml)
