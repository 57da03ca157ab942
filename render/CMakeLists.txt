# render/ needs sim's and predictor's headers only (plain value types), not their libraries:
# linking them would pull libsumo and LibTorch into every picture-making program.
lgt_library(render PUBLIC lgt::maps PRIVATE OSMesa PNG::PNG PkgConfig::LIBDEFLATE nlohmann_json::nlohmann_json)
target_include_directories(lgt_render PUBLIC
  ${PROJECT_SOURCE_DIR}/sim/include ${PROJECT_SOURCE_DIR}/predictor/include)

# The snapshot taker, a closed-loop observer: links sim (and so libsumo), so it lives in a
# library of its own that only the loop's users link.
add_subdirectory(loop)
