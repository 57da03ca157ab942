#include "lgt/core/scene.h"

namespace lgt::core {

const char* to_string(AgentClass c) {
  switch (c) {
    case AgentClass::kCar:
      return "car";
    case AgentClass::kBus:
      return "bus";
    case AgentClass::kTruck:
      return "truck";
    case AgentClass::kMotorcycle:
      return "motorcycle";
    case AgentClass::kBicycle:
      return "bicycle";
    case AgentClass::kOther:
      return "other";
  }
  return "other";
}

bool agent_class_from_string(std::string_view name, AgentClass* out) {
  for (int c = 0; c < kNumAgentClasses; ++c) {
    const auto cls = static_cast<AgentClass>(c);
    if (name == to_string(cls)) {
      *out = cls;
      return true;
    }
  }
  return false;
}

AgentClass agent_class_from_sumo(const std::string& vclass) {
  if (vclass == "passenger" || vclass == "private" || vclass == "taxi" || vclass == "evehicle" ||
      vclass == "emergency" || vclass == "authority" || vclass == "army" || vclass == "vip" ||
      vclass == "custom1" || vclass == "custom2") {
    return AgentClass::kCar;
  }
  if (vclass == "bus" || vclass == "coach") return AgentClass::kBus;
  if (vclass == "truck" || vclass == "trailer" || vclass == "delivery") return AgentClass::kTruck;
  if (vclass == "motorcycle" || vclass == "moped") return AgentClass::kMotorcycle;
  if (vclass == "bicycle") return AgentClass::kBicycle;
  return AgentClass::kOther;
}

}  // namespace lgt::core
