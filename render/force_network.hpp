// The force network: the contacts of a frame (FrameInput::contacts) as
// lines between the two particles' centres, in the network colour, as wide
// as |F_n| says (a contact of settings.force_scale or more: as wide as the
// smaller particle's radius on the picture; at least one pixel). Drawn over
// the spheres and under the translucent faces, like an X-ray of the bed.
// And the per-particle sum of |F_n| that colours by force.
#pragma once
#include <vector>

#include "render/camera.hpp"
#include "render/frame_input.hpp"
#include "render/overlay.hpp"
#include "render/settings.hpp"

namespace tinydem::render {

// The sum of |F_n| over each particle's contacts, per row of f. Summed in an
// order fixed by the particles' ids, whatever the order of f.contacts, so
// that the colours do not depend on the solver's thread count. Contacts
// naming rows out of range are skipped.
std::vector<double> particle_forces(const FrameInput& f);

// The full width of a contact's line, in pixels, and its width for |F_n| =
// fn: linear in fn up to force_scale, at least one pixel.
double network_width(double fn, double force_scale, double full_width);

// Triangles (pixels from the top left, as the overlay's) of the network of f
// seen through v in a width x height picture.
std::vector<OverlayVertex> network_geometry(const FrameInput& f, const RenderSettings& s, const View& v, int width,
                                            int height);

}  // namespace tinydem::render
