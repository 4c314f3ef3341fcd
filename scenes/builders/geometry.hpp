// Shared pieces of the geometry builders (scenes/builders/*.cpp): element
// constructors, surfaces of revolution, and the builder entry points that
// builders.cpp dispatches to. Not part of the scene-facing interface.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "scenes/builders/builders.hpp"

namespace tinydem::geometry {

constexpr double kPi = 3.14159265358979323846;

// Shortest decimal form that a message can show: 0.05, 1e-06.
std::string show(double x);

Element segment(const Vec3& a, const Vec3& b, double radius);
Element triangle(const Vec3& a, const Vec3& b, const Vec3& c, double radius);
// The parallelogram a, b, a + (b - a) + (d - a), d; normal (b - a) x (d - a).
Element rectangle(const Vec3& a, const Vec3& b, const Vec3& d, double radius);

// Profile points (r, z): r from the axis, z from the centre's height.
using Profile = std::vector<std::array<double, 2>>;

// The point at radius r, height z above centre.z, angle 2 pi j / segments
// about the vertical axis through centre (j taken modulo segments, so that
// the seam reuses the first column's coordinates exactly).
Vec3 ring_point(const Vec3& centre, double r, double z, int j, int segments);

// The surface swept by the profile polyline about the vertical axis through
// centre. Each band between consecutive points is two triangles, one at a
// pole (a point with r = 0), or a rectangle where both radii are equal (a
// cylinder band). A face's normal is (dz, -dr) in the (r, z) plane of its
// band: a profile that runs from a bottom pole up to a top pole with the
// solid on its left (towards the axis) gives outward normals. Neighbouring
// bands share vertex coordinates exactly. The profile must have no two
// consecutive equal points and no band on the axis (see profile_problem).
std::vector<Element> revolve(const Profile& profile, const Vec3& centre, int segments, double radius);

// Empty when revolve makes a valid surface of the profile: r >= 0, poles
// only at its ends, consecutive points distinct, no crossings or fold-backs.
// A profile whose last point equals its first is closed (a torus).
std::string profile_problem(const Profile& profile);

// The most elements one builder call may make (about 20 MB); a larger
// request fails on key naming the count, before anything is allocated.
constexpr double kMaxElements = 2e5;
void check_count(const BuilderArgs& args, const std::string& key, double count);

// Common keys.
double element_radius(const BuilderArgs& args);   // "radius", >= 0, default 0
int segments(const BuilderArgs& args, int fallback);  // "segments" around, in [3, 4096]
// v rotated about the axis through centre by angle (radians).
Vec3 rotated(const Vec3& v, const Vec3& centre, const Vec3& axis, double angle);

// Builder entry points (one file per family).
std::vector<BuiltPart> build_revolution(const BuilderArgs& args);
std::vector<BuiltPart> build_hourglass(const BuilderArgs& args);
std::vector<BuiltPart> build_funnel(const BuilderArgs& args);
std::vector<BuiltPart> build_silo(const BuilderArgs& args);
std::vector<BuiltPart> build_box(const BuilderArgs& args);
std::vector<BuiltPart> build_plate(const BuilderArgs& args);
std::vector<BuiltPart> build_disc(const BuilderArgs& args);
std::vector<BuiltPart> build_track(const BuilderArgs& args);
std::vector<BuiltPart> build_bend(const BuilderArgs& args);
std::vector<BuiltPart> build_rough_base(const BuilderArgs& args);  // rough_base.cpp
std::vector<BuiltPart> build_drum(const BuilderArgs& args);        // drum.cpp

}  // namespace tinydem::geometry
