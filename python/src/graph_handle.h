// mvdc.Graph on the Python side: a shared handle to one immutable graph.
#pragma once

#include <memory>

#include "framework/graph.h"

namespace mvdc::python {

struct GraphHandle {
  std::shared_ptr<const Graph> graph;
};

}  // namespace mvdc::python
