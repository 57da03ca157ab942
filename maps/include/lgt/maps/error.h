// lgt::Error and lgt::InputError (lgt/core/error.h), and the lane graph's own MapError.
#pragma once

#include "lgt/core/error.h"

namespace lgt::maps {

// A query with an id that is not in the graph, or a graph assembled inconsistently in code:
// a broken contract, not bad user input.
class MapError : public lgt::Error {
 public:
  using lgt::Error::Error;
};

}  // namespace lgt::maps
