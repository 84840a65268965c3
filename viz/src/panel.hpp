#pragma once
// The panel beside a run's map: title, time, per-robot errors, traffic and a legend.

#include "cmcl/viz/run_pictures.hpp"

namespace cmcl::viz {

/// Adds the panel of `run` to `scene`, right of the map of `layout`: text as HUD lines, the
/// legend's swatches as layers in the panel's world rectangle.
void add_panel(render::Scene& scene, const PictureLayout& layout, const RunView& run);

}  // namespace cmcl::viz
