# render/ draws core's plain value types (scene, forecast, grade) and reads run folders
# through core; it links neither sim nor predictor, so no picture-making program pulls in
# libsumo or LibTorch.
lgt_library(render PUBLIC lgt::maps PRIVATE OSMesa PNG::PNG PkgConfig::LIBDEFLATE nlohmann_json::nlohmann_json)

# The snapshot taker, a closed-loop observer: links sim (and so libsumo), so it lives in a
# library of its own that only the loop's users link.
add_subdirectory(loop)
