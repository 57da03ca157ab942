// Pixel-level checks of the scene renderer on the hand-built demo graph (render/demo.h):
//
//            -E0 (westbound)          <- double yellow between the directions
//   x=-60 ------------------------ 0 | J | 16 -------- 60   E0_1 (target veh0), E0_0
//                                      |  right turn
//                                      E2 (southbound, x = 12)
#include "lgt/render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "lgt/maps/error.h"
#include "lgt/render/context.h"
#include "lgt/render/demo.h"
#include "lgt/render/png.h"

namespace lgt::render {
namespace {

int channel_diff(Rgba a, Rgba b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

Layers nothing_but_vehicles() {
  Layers l;
  l.lanes = l.trajectories = l.header = l.legend = l.scale_bar = false;
  return l;
}

std::size_t count_not(const Image& img, Rgba c, int y0, int y1) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) != c ? 1 : 0;
  }
  return n;
}

TEST(SceneRenderer, VehicleBoxHasItsClassColourAtItsPosition) {
  SceneRenderer r(512, 512);
  const auto g = demo_graph();
  const auto sc = demo_scene();
  for (ViewKind kind : {ViewKind::kTarget, ViewKind::kScene}) {
    const View view = r.view_of(kind, g, sc, 120.0);
    Layers layers;
    layers.trajectories = false;  // lines and labels may cross other vehicles
    const Image img = r.render(g, sc, view, layers);
    for (const auto& v : sc.vehicles) {
      const Eigen::Vector2d p = view.to_pixel(v.center_m);
      if (p.x() < 2 || p.y() < 2 || p.x() > 510 || p.y() > 510) continue;
      EXPECT_EQ(img.at(static_cast<int>(p.x()), static_cast<int>(p.y())), class_color(v.cls))
          << v.id << " at pixel " << p.transpose();
    }
  }
  // With everything drawn, the target box lies on top of its own trajectories.
  const View view = r.view_of(ViewKind::kTarget, g, sc, 120.0);
  const Image img = r.render(g, sc, view);
  EXPECT_EQ(img.at(256, 256), class_color(core::AgentClass::kCar));
}

// Calls fn(x, y) for every pixel of img within `reach` pixels (a square) of c.
template <typename Fn>
void for_each_pixel_near(const Image& img, const Eigen::Vector2d& c, int reach, Fn fn) {
  for (int y = std::max(0, int(c.y()) - reach); y < std::min(img.height, int(c.y()) + reach); ++y) {
    for (int x = std::max(0, int(c.x()) - reach); x < std::min(img.width, int(c.x()) + reach);
         ++x) {
      fn(x, y);
    }
  }
}

TEST(SceneRenderer, ADrivenVehicleIsRingedInTheDrivenColour) {
  SceneRenderer r(512, 512);
  const auto g = demo_graph();
  auto sc = demo_scene();
  ASSERT_GE(sc.vehicles.size(), 2u);
  const View view = r.view_of(ViewKind::kScene, g, sc, 120.0);
  const auto ringed = [&](const core::VehicleState& v, const Image& img) {
    // Pixels of the driven colour within 4 m of the box centre.
    const Eigen::Vector2d c = view.to_pixel(v.center_m);
    const int reach = static_cast<int>(std::ceil(4.0 * view.px_per_m()));
    std::size_t n = 0;
    for_each_pixel_near(img, c, reach, [&](int x, int y) {
      n += channel_diff(img.at(x, y), palette::kDriven) < 8 ? 1 : 0;
    });
    return n;
  };
  const Image plain = r.render(g, sc, view, nothing_but_vehicles());
  for (const auto& v : sc.vehicles) EXPECT_EQ(ringed(v, plain), 0u) << v.id;
  const core::VehicleState& driven = sc.vehicles[1];
  sc.driven_ids = {driven.id};
  const Image img = r.render(g, sc, view, nothing_but_vehicles());
  EXPECT_GT(ringed(driven, img), 20u);
  // The box keeps its class colour inside the ring.
  const Eigen::Vector2d p = view.to_pixel(driven.center_m);
  EXPECT_EQ(img.at(static_cast<int>(p.x()), static_cast<int>(p.y())), class_color(driven.cls));
}

// A turn signal lights the corners of its side of the box, and only those.
TEST(SceneRenderer, ATurnSignalLightsItsSideOfTheBox) {
  SceneRenderer r(512, 512);
  const auto g = demo_graph();
  auto sc = demo_scene();
  ASSERT_GE(sc.vehicles.size(), 2u);
  const View view = r.view_of(ViewKind::kScene, g, sc, 120.0);
  core::VehicleState& v = sc.vehicles[0];
  // Blinker pixels within 3 m of the box centre, on the vehicle's left and right.
  const auto lit = [&](const Image& img) {
    const Eigen::Vector2d c = view.to_pixel(v.center_m);
    const Eigen::Vector2d left = view.to_pixel(
        v.center_m + Eigen::Vector2d(-std::sin(v.heading_rad), std::cos(v.heading_rad)));
    const int reach = static_cast<int>(std::ceil(3.0 * view.px_per_m()));
    std::pair<std::size_t, std::size_t> n{0, 0};
    for_each_pixel_near(img, c, reach, [&](int x, int y) {
      if (channel_diff(img.at(x, y), palette::kBlinker) >= 8) return;
      const bool on_left = (Eigen::Vector2d(x, y) - c).dot(left - c) > 0;
      (on_left ? n.first : n.second) += 1;
    });
    return n;
  };
  using N = std::pair<std::size_t, std::size_t>;
  EXPECT_EQ(lit(r.render(g, sc, view, nothing_but_vehicles())), (N{0, 0}));
  v.blinkers = core::kLeftBlinker;
  const auto left = lit(r.render(g, sc, view, nothing_but_vehicles()));
  EXPECT_GT(left.first, 4u);
  EXPECT_EQ(left.second, 0u);
  v.blinkers = core::kRightBlinker | core::kLeftBlinker;
  const auto both = lit(r.render(g, sc, view, nothing_but_vehicles()));
  EXPECT_GT(both.first, 4u);
  EXPECT_GT(both.second, 4u);
}

// The legend names what the picture shows: a blinking motorcycle of the scene outside the
// frame gets neither a class row nor a turn-signal row (their swatches are the only
// pixels of those colours in a picture of vehicles and legend alone).
TEST(SceneRenderer, TheLegendNamesOnlyWhatThePictureShows) {
  SceneRenderer r(512, 512);
  const auto g = demo_graph();
  auto sc = demo_scene();
  for (const auto& v : sc.vehicles) {
    ASSERT_NE(v.cls, core::AgentClass::kMotorcycle) << "the test needs a class the scene lacks";
    ASSERT_EQ(v.blinkers, 0) << v.id;
  }
  const View view = r.view_of(ViewKind::kScene, g, sc, 120.0);
  Layers layers = nothing_but_vehicles();
  layers.legend = true;
  const auto pixels = [](const Image& img, Rgba c) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) n += channel_diff(img.at(x, y), c) < 8 ? 1 : 0;
    }
    return n;
  };
  core::VehicleState moto = sc.vehicles[0];
  moto.id = "moto";
  moto.cls = core::AgentClass::kMotorcycle;
  moto.blinkers = core::kLeftBlinker;
  moto.center_m += Eigen::Vector2d(1000.0, 0.0);  // far outside the 120 m frame
  sc.vehicles.push_back(moto);
  const Image outside = r.render(g, sc, view, layers);
  EXPECT_EQ(pixels(outside, class_color(core::AgentClass::kMotorcycle)), 0u);
  EXPECT_EQ(pixels(outside, palette::kBlinker), 0u);
  sc.vehicles.back().center_m = sc.vehicles[0].center_m + Eigen::Vector2d(0.0, 8.0);  // in it
  const Image inside = r.render(g, sc, view, layers);
  EXPECT_GT(pixels(inside, class_color(core::AgentClass::kMotorcycle)), 20u);
  EXPECT_GT(pixels(inside, palette::kBlinker), 8u);
}

TEST(SceneRenderer, EmptySceneIsBackgroundOnly) {
  SceneRenderer r(200, 120);
  const maps::LaneGraph empty;
  const ForecastScene none;
  const Image img = r.render(empty, none, r.view_of(ViewKind::kScene, empty, none));
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 120);
  EXPECT_EQ(count_not(img, palette::kBackground, 0, img.height), 0u);
}

TEST(SceneRenderer, ImageIsNotUpsideDownOrMirrored) {
  SceneRenderer r(200, 200);
  const maps::LaneGraph empty;
  ForecastScene sc;
  core::VehicleState v;
  v.id = "north";
  v.cls = core::AgentClass::kBus;
  v.center_m = {30.0, 30.0};  // north-east of the centre
  sc.vehicles.push_back(v);
  const View view = View::centered({0.0, 0.0}, M_PI / 2.0, 100.0, 200, 200);  // north up, 2 px/m
  const Image img = r.render(empty, sc, view, nothing_but_vehicles());
  EXPECT_GT(count_not(img, palette::kBackground, 0, 100), 0u);
  EXPECT_EQ(count_not(img, palette::kBackground, 100, 200), 0u);
  EXPECT_EQ(img.at(160, 40), class_color(core::AgentClass::kBus));  // right half, top half
  EXPECT_EQ(img.at(40, 40), palette::kBackground);
}

TEST(SceneRenderer, TargetViewPutsTheHeadingUp) {
  SceneRenderer r(200, 200);
  const maps::LaneGraph empty;
  ForecastScene sc;
  sc.target_id = "t";
  core::VehicleState t;
  t.id = "t";
  t.center_m = {100.0, 50.0};
  t.heading_rad = M_PI;  // driving west
  core::VehicleState ahead = t;
  ahead.id = "ahead";
  ahead.cls = core::AgentClass::kTruck;
  ahead.center_m = {85.0, 50.0};  // 15 m west: ahead of the target
  core::VehicleState left = t;
  left.id = "left";
  left.cls = core::AgentClass::kBicycle;
  left.center_m = {100.0, 40.0};  // 10 m south: on the target's left when it drives west
  sc.vehicles = {t, ahead, left};
  const View view = r.view_of(ViewKind::kTarget, empty, sc, 50.0);  // 4 px/m
  const Image img = r.render(empty, sc, view, nothing_but_vehicles());
  EXPECT_EQ(img.at(100, 100), class_color(core::AgentClass::kCar));
  EXPECT_EQ(img.at(100, 40), class_color(core::AgentClass::kTruck));
  EXPECT_EQ(img.at(60, 100), class_color(core::AgentClass::kBicycle));
}

TEST(SceneRenderer, AFutureBeyondTheTargetViewWidensItHeadingKept) {
  SceneRenderer r(200, 100);
  ForecastScene sc;
  sc.target_id = "t";
  core::VehicleState t;
  t.id = "t";
  t.center_m = {100.0, 50.0};
  t.heading_rad = M_PI / 2.0;  // driving north at motorway speed
  sc.vehicles = {t};
  for (int i = 1; i <= 60; ++i) sc.truth.emplace_back(100.0, 50.0 + 3.3 * i);  // 198 m ahead
  sc.modes = {sc.truth, sc.truth};
  for (auto& p : sc.modes[1]) p.x() += 6.0;  // two lanes to the right
  sc.probabilities = {0.5, 0.5};
  const View near = r.view_of(ViewKind::kTarget, maps::LaneGraph{}, sc, 50.0);  // 2 px/m
  const View wide = SceneRenderer::showing_future(near, sc);
  EXPECT_DOUBLE_EQ(wide.rotation_rad(), near.rotation_rad());
  EXPECT_LT(wide.px_per_m(), near.px_per_m());
  const double margin = 0.04 * 100;
  std::vector<Eigen::Vector2d> framed = {t.center_m, sc.modes[1].back()};
  framed.insert(framed.end(), sc.truth.begin(), sc.truth.end());
  for (const auto& p : framed) {
    const Eigen::Vector2d px = wide.to_pixel(p);
    EXPECT_GE(px.x(), margin - 1e-6);
    EXPECT_LE(px.x(), 200 - margin + 1e-6);
    EXPECT_GE(px.y(), margin - 1e-6);
    EXPECT_LE(px.y(), 100 - margin + 1e-6);
  }
  // The target still drives up the picture: its end is above its start.
  EXPECT_LT(wide.to_pixel(sc.truth.back()).y(), wide.to_pixel(t.center_m).y());
  // The 198 m along the heading fill the free height (92 px), not more.
  EXPECT_NEAR(wide.px_per_m(), 92.0 / 198.0, 1e-6);

  // A future that fits leaves the view as it was.
  ForecastScene slow = sc;
  for (auto* m : {&slow.truth, &slow.modes[0], &slow.modes[1]}) {
    for (auto& p : *m) p = t.center_m + 0.1 * (p - t.center_m);
  }
  const View same = SceneRenderer::showing_future(near, slow);
  EXPECT_DOUBLE_EQ(same.px_per_m(), near.px_per_m());
  EXPECT_TRUE(same.to_pixel(t.center_m).isApprox(near.to_pixel(t.center_m)));
}

TEST(SceneRenderer, TextIsDrawn) {
  SceneRenderer r(400, 300);
  const auto g = demo_graph();
  ForecastScene a = demo_scene(), b = demo_scene();
  b.time_s = 987.6;
  b.target_id = "other-vehicle";
  b.metrics->min_fde6 = 8.88;
  Layers only_header = nothing_but_vehicles();
  only_header.vehicles = false;
  only_header.header = true;
  const View view = View::centered({0, 0}, M_PI / 2, 100, 400, 300);
  const Image ia = r.render(g, a, view, only_header), ib = r.render(g, b, view, only_header);
  std::size_t differ = 0, ink = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 250; ++x) {
      differ += ia.at(x, y) != ib.at(x, y) ? 1 : 0;
      ink += channel_diff(ia.at(x, y), palette::kText) < 60 ? 1 : 0;  // dark text pixels
    }
  }
  EXPECT_GT(differ, 50u);
  EXPECT_GT(ink, 20u);
}

TEST(SceneRenderer, WorksWithoutADisplay) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  SceneRenderer r(64, 64);
  const auto g = demo_graph();
  const Image img = r.render_map(g);
  EXPECT_GT(count_not(img, palette::kBackground, 0, 64), 0u);
}

TEST(SceneRenderer, ResizeKeepsWorking) {
  SceneRenderer r(100, 100);
  const auto g = demo_graph();
  r.resize(300, 150);
  const Image img = r.render_map(g);
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 150);
  EXPECT_GT(count_not(img, palette::kBackground, 0, 150), 0u);
}

TEST(SceneRenderer, BadSizesAreInputErrors) {
  EXPECT_THROW(SceneRenderer(0, 100), InputError);
  EXPECT_THROW(SceneRenderer(100, kMaxImageSizePx + 1), InputError);
  EXPECT_THROW(SceneRenderer(-5, 100), InputError);
  EXPECT_THROW(View::centered({0, 0}, 0.0, 0.0, 100, 100), InputError);
  EXPECT_THROW(render_map_png(demo_graph(), "/tmp/never.png", 0), InputError);
  EXPECT_THROW(render_map_png(demo_graph(), "/tmp/never.png", 9000), InputError);
  try {
    check_image_size(0, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("8192"), std::string::npos) << e.what();
  }
}

TEST(SceneRenderer, UnknownTargetIsAnInputErrorNamingIt) {
  SceneRenderer r(64, 64);
  const auto g = demo_graph();
  ForecastScene sc = demo_scene();
  sc.target_id = "ghost_17";
  try {
    r.view_of(ViewKind::kTarget, g, sc);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ghost_17"), std::string::npos) << e.what();
  }
}

TEST(SceneRenderer, ModesAndProbabilitiesMustAgree) {
  SceneRenderer r(64, 64);
  const auto g = demo_graph();
  ForecastScene sc = demo_scene();
  sc.probabilities.pop_back();
  EXPECT_THROW(r.render(g, sc, r.view_of(ViewKind::kScene, g, sc)), Error);
}

// Golden picture: the demo scene, target view, 256 x 256. Regenerate after an intended
// change of the drawing with  LGT_UPDATE_GOLDEN=1 ./render_test --gtest_filter=*Golden*
// and look at tests/render/data/golden_target_256.png before committing it.
TEST(SceneRenderer, TrafficLightsColourTheirJunctionLanes) {
  // The demo's approach E0_0 has two junction lanes: straight on (:J_0_0, along y = -4.8)
  // and right (:J_1_0, the same first 10 m). Red for straight, green for right: the
  // overlapping start shows red (drawn last); green for :J_2_0 (y = -1.6).
  SceneRenderer r(512, 512);
  const auto g = demo_graph();
  auto sc = demo_scene();
  sc.vehicles.clear();
  sc.history.clear();
  sc.truth.clear();
  sc.modes.clear();
  sc.probabilities.clear();
  sc.target_id.clear();
  const View view = View::centered({3.0, -3.2}, M_PI / 2, 32.0, 512, 512);  // north up, 16 px/m
  Layers layers;
  layers.legend = false;
  layers.header = false;
  const Image dark = r.render(g, sc, view, layers);
  sc.signal_lanes = std::make_shared<const std::vector<std::string>>(
      std::vector<std::string>{":J_0_0", ":J_1_0", ":J_2_0"});
  sc.signal_states = "rGg";
  const Image lit = r.render(g, sc, view, layers);
  const auto at = [&](const Image& img, double x, double y) {
    const Eigen::Vector2d p = view.to_pixel({x, y});
    return img.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  EXPECT_EQ(at(lit, 3.0, -4.8), palette::kSignalRed);
  EXPECT_EQ(at(lit, 3.0, -1.6), palette::kSignalGreen);
  EXPECT_NE(at(dark, 3.0, -4.8), palette::kSignalRed);
  // Beyond 6 m the lanes look as before; with the layer off, nothing is drawn.
  EXPECT_EQ(at(lit, 9.0, -1.6), at(dark, 9.0, -1.6));
  layers.signals = false;
  const Image off = r.render(g, sc, view, layers);
  EXPECT_EQ(at(off, 3.0, -4.8), at(dark, 3.0, -4.8));
}

TEST(SceneRenderer, MatchesGoldenImage) {
  const std::filesystem::path golden =
      std::filesystem::path(LGT_TEST_DATA_DIR) / "golden_target_256.png";
  SceneRenderer r(256, 256);
  const auto g = demo_graph();
  const auto sc = demo_scene();
  const Image img = r.render(g, sc, r.view_of(ViewKind::kTarget, g, sc, 120.0));
  const char* update = std::getenv("LGT_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    write_png(img, golden);
    GTEST_SKIP() << "wrote " << golden;
  }
  const Image want = read_png(golden);
  ASSERT_EQ(want.width, img.width);
  ASSERT_EQ(want.height, img.height);
  constexpr int kTolerance = 24;         // per channel: rasteriser / MSAA resolve differences
  constexpr double kMaxFraction = 0.01;  // of pixels beyond the tolerance
  std::size_t bad = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x)
      bad += channel_diff(img.at(x, y), want.at(x, y)) > kTolerance ? 1 : 0;
  }
  const double fraction = static_cast<double>(bad) / (img.width * img.height);
  if (fraction > kMaxFraction)
    write_png(img, std::filesystem::temp_directory_path() / "golden_target_256.actual.png");
  EXPECT_LE(fraction, kMaxFraction)
      << bad << " pixels differ; actual picture written to "
      << std::filesystem::temp_directory_path() / "golden_target_256.actual.png";
}

}  // namespace
}  // namespace lgt::render
