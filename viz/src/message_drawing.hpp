#pragma once
// A belief message drawn from its geometry on a run's picture.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/render/scene.hpp"

namespace cmcl::viz {

/// DET boxes shaded by density, Gaussians as 2-sigma ellipses with their centres, equal-weight
/// points as dots, other representatives as dots sized by weight.
void add_message(render::Scene& scene, const localization::ExchangeMessage& message);

}  // namespace cmcl::viz
