// libsumocpp pulls libGL into the lgt process. This program is linked against libGL ahead
// of libOSMesa (see CMakeLists.txt) to prove that pictures still come out: all GL calls go
// through OSMesaGetProcAddress, never through the global gl* symbols libGL would capture.
#include <gtest/gtest.h>

#include "lgt/render/demo.h"
#include "lgt/render/scene_renderer.h"

namespace lgt::render {
namespace {

TEST(LibGlCoexistence, RendersEvenWithLibGlLoadedFirst) {
  SceneRenderer r(128, 128);
  const auto g = demo_graph();
  const auto sc = demo_scene();
  const View view = r.view_of(ViewKind::kTarget, g, sc, 30.0);
  Layers layers;
  layers.header = layers.legend = false;
  const Image img = r.render(g, sc, view, layers);
  EXPECT_EQ(img.at(64, 64), class_color(core::AgentClass::kCar));
}

}  // namespace
}  // namespace lgt::render
