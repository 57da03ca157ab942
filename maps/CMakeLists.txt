lgt_library(maps PUBLIC lgt::core Eigen3::Eigen PRIVATE pugixml::pugixml nlohmann_json::nlohmann_json)
