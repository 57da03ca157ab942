lgt_library(maps PUBLIC Eigen3::Eigen PRIVATE pugixml::pugixml nlohmann_json::nlohmann_json)
