# lgt_render_loop: render's closed-loop observer (pictures of chosen forecasts of a run).
lgt_library(render_loop PUBLIC lgt::render lgt::sim)
