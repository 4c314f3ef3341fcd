// One frame as the renderer sees it: read-only views of particle columns
// and of the mesh. The renderer never owns or changes solver state.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/mesh.hpp"
#include "solver/quat.hpp"
#include "solver/vec3.hpp"

namespace tinydem::render {

// A read-only view of n values (std::span is C++20).
template <class T>
struct Span {
  const T* data = nullptr;
  std::size_t size = 0;

  Span() = default;
  Span(const T* d, std::size_t n) : data(d), size(n) {}
  Span(const std::vector<T>& v) : data(v.data()), size(v.size()) {}  // NOLINT: implicit on purpose
  const T& operator[](std::size_t i) const { return data[i]; }
  bool empty() const { return size == 0; }
};

// A contact between two particles: their ROW indices into the frame's
// columns (not ids) and the magnitude of the normal force, N.
struct Contact {
  std::uint32_t a = 0, b = 0;
  double fn = 0;
};

struct FrameInput {
  // Particle columns of equal length; `id` may be empty (then the row index
  // is the id). Spheres are drawn in id order, whatever the column order.
  Span<Vec3> x;
  Span<double> R;
  Span<Quat> q;      // body -> world
  Span<Vec3> v;      // may be empty unless colouring by speed
  Span<std::uint32_t> id;
  Span<std::uint32_t> species;  // may be empty unless colouring by species
  Span<std::uint8_t> material;  // index into the materials (Particles::material); may be empty unless by material
  Span<double> value;           // may be empty unless colouring by value (a per-particle quantity)
  // Particle-particle contacts, any order (mesh contacts are left out): the
  // force network, and colours by force. May be empty.
  Span<Contact> contacts;
  const Mesh* mesh = nullptr;  // elements of inactive groups are not drawn

  double time = 0;
  bool has_time = true;  // false: the overlay shows no time (a frame of unknown time)
  int frame = 0;

  std::size_t count() const { return x.size; }
};

}  // namespace tinydem::render
