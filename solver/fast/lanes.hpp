// Vectors of N values stored component by component (structure of arrays):
// the layout that lets the compiler run one loop iteration per lane in a
// vector register. get/set move one lane in or out as a Vec3 or Quat.
#pragma once
#include "solver/quat.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

template <int N>
struct Lanes3 {
  double x[N], y[N], z[N];
  Vec3 get(int l) const { return {x[l], y[l], z[l]}; }
  void set(int l, const Vec3& a) { x[l] = a.x, y[l] = a.y, z[l] = a.z; }
};

template <int N>
struct LanesQuat {
  double w[N], x[N], y[N], z[N];
  Quat get(int l) const { return {w[l], x[l], y[l], z[l]}; }
  void set(int l, const Quat& a) { w[l] = a.w, x[l] = a.x, y[l] = a.y, z[l] = a.z; }
};

}  // namespace tinydem
