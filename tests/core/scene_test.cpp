#include "lgt/core/scene.h"

#include <gtest/gtest.h>

#include "lgt/core/html.h"

namespace lgt::core {
namespace {

TEST(AgentClass, NamesRoundTripAndUnknownNamesAreRefused) {
  for (int c = 0; c < kNumAgentClasses; ++c) {
    const auto cls = static_cast<AgentClass>(c);
    AgentClass back = AgentClass::kOther;
    ASSERT_TRUE(agent_class_from_string(to_string(cls), &back)) << to_string(cls);
    EXPECT_EQ(back, cls);
  }
  AgentClass untouched = AgentClass::kBus;
  EXPECT_FALSE(agent_class_from_string("Car", &untouched));
  EXPECT_FALSE(agent_class_from_string("", &untouched));
  EXPECT_EQ(untouched, AgentClass::kBus);
  EXPECT_EQ(agent_class_from_sumo("coach"), AgentClass::kBus);
  EXPECT_EQ(agent_class_from_sumo("delivery"), AgentClass::kTruck);
  EXPECT_EQ(agent_class_from_sumo("tram"), AgentClass::kOther);
}

TEST(SignalAspect, SumoLettersReadAsADriverSeesThem) {
  EXPECT_EQ(signal_aspect('G'), SignalAspect::kGreen);
  EXPECT_EQ(signal_aspect('s'), SignalAspect::kGreen);
  EXPECT_EQ(signal_aspect('y'), SignalAspect::kAmber);
  EXPECT_EQ(signal_aspect('u'), SignalAspect::kRed);
  EXPECT_EQ(signal_aspect('O'), SignalAspect::kNone);
}

TEST(Html, EscapesTheFourSpecialCharactersOnly) {
  EXPECT_EQ(html_escape("a<b & \"c\">d'"), "a&lt;b &amp; &quot;c&quot;&gt;d'");
  EXPECT_EQ(html_escape(""), "");
}

}  // namespace
}  // namespace lgt::core
