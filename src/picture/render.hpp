// Draws a map document with cairo: heat map (viridis), colour bar, axes, singular set, title.
#pragma once

#include <cairo.h>

#include "map_document.hpp"

namespace moro::picture {

struct RenderOptions {
  double width = 800, height = 600;  // the surface's size, pixels (PNG) or points (SVG, PDF)
  bool log_scale = false;            // colour by log10 of the value; values <= 0 as the lowest
};

// Draws `d` onto `cr`, whose target is width x height units. Leaves any cairo error in cr.
void render_map(cairo_t* cr, const MapDocument& d, const RenderOptions& o);

}  // namespace moro::picture
