// Helpers shared by the maps tests: fixture paths and a wrapper for inline SUMO nets.
#pragma once

#include <string>

namespace lgt::maps::test {

inline std::string fixture(const std::string& name) {
  return std::string(LGT_TEST_DATA_DIR) + "/" + name;
}

// A SUMO net document around edges and connections written inline (what netconvert writes,
// minus what the lane graph ignores: junctions, tlLogics, requests).
inline std::string net(const std::string& body, bool lefthand = false) {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9")") +
         (lefthand ? R"( lefthand="true")" : "") + ">\n" +
         R"(  <location netOffset="0.00,0.00" convBoundary="0,0,100,100" projParameter="!"/>)" +
         "\n" + body + "</net>\n";
}

}  // namespace lgt::maps::test
