// The motion of one node of the graph (a target or a virtual object), world frame, node axes.
#pragma once

#include "framework/types.h"

namespace mvdc {

struct NodeMotion {
  AxisVector x;    ///< position, m
  AxisVector dx;   ///< velocity, m/s
  AxisVector ddx;  ///< acceleration, m/s^2

  void resize(int axes) {
    x.setZero(axes);
    dx.setZero(axes);
    ddx.setZero(axes);
  }
};

}  // namespace mvdc
