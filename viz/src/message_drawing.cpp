#include "message_drawing.hpp"
#include "style.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace cmcl::viz {

using namespace style;

// The message drawn from its geometry: DET boxes shaded by density, Gaussians as 2-sigma ellipses
// with their centres, equal-weight points as dots, other representatives as dots sized by weight.
void add_message(render::Scene& scene, const localization::ExchangeMessage& message) {
  const localization::MessageGeometry g = localization::message_geometry(message);
  if (!g.boxes.empty()) {
    double densest = 0.0;
    for (const auto& b : g.boxes) densest = std::max(densest, b.density);
    for (const auto& b : g.boxes) {
      const float shade = densest > 0 ? static_cast<float>(b.density) / static_cast<float>(densest) : 0.0f;
      scene.add(render::Boxes{{{b.min_m.x(), b.min_m.y(), b.max_m.x(), b.max_m.y()}},
                              render::with_alpha(kMessage, 0.05f + 0.45f * shade),
                              darker(kMessage),
                              1.5f});
    }
  } else if (!g.gaussians.empty()) {
    render::Markers centres{{}, render::MarkerShape::kCircle, kMessage, 6, true, 1};
    for (const auto& c : g.gaussians) {
      scene.add(render::Ellipse{vec(c.mean_m), c.covariance_m2(0, 0), c.covariance_m2(0, 1), c.covariance_m2(1, 1), 2.0,
                                render::with_alpha(kMessage, 0.18f), darker(kMessage), 2});
      centres.positions_m.push_back(vec(c.mean_m));
    }
    scene.add(std::move(centres));
  } else if (std::adjacent_find(g.weights.begin(), g.weights.end(), std::not_equal_to<>()) == g.weights.end()) {
    // A few points get a dark ring each; a dense set is drawn as plain dots (rings would merge).
    const bool many = g.points.size() > 512;
    render::Markers dots{{},
                         many ? render::MarkerShape::kSquare : render::MarkerShape::kCircle,
                         render::with_alpha(kMessage, 0.9f),
                         many ? 3.0f : 5.0f,
                         true,
                         1};
    dots.positions_m.reserve(g.points.size());
    for (const auto& q : g.points) dots.positions_m.push_back(vec(q));
    render::Markers rings = dots;
    rings.color = darker(kMessage, 0.5f);
    rings.filled = false;
    rings.size_px += 1;
    scene.add(std::move(dots));
    if (g.points.size() <= 24) scene.add(std::move(rings));
  } else {
    for (std::size_t i = 0; i < g.points.size(); ++i) {
      const float size = static_cast<float>(5.0 + 14.0 * std::sqrt(g.weights[i]));
      scene.add(render::Markers{{vec(g.points[i])}, render::MarkerShape::kCircle, render::with_alpha(kMessage, 0.85f), size, true, 1});
      scene.add(render::Markers{{vec(g.points[i])}, render::MarkerShape::kCircle, kBlack, size + 1, false, 1});
    }
  }
}

}  // namespace cmcl::viz
