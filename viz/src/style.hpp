#pragma once
// The colours and measures that the pictures of a run share (docs/cli.md, "Pictures"): the
// scene (run_pictures.cpp), the panel (panel.cpp) and the message (message_drawing.cpp).

#include "cmcl/viz/run_pictures.hpp"

namespace cmcl::viz::style {

using render::Color;

inline constexpr Color kBlack{0, 0, 0, 1};
inline constexpr Color kText = render::rgba8(30, 30, 30);
inline constexpr Color kGreyText = render::rgba8(110, 110, 110);
inline constexpr Color kMessage = render::rgba8(0, 158, 60);     ///< what was sent: green
inline constexpr Color kDetection = render::rgba8(214, 39, 40);  ///< camera detections: red
inline constexpr double kMessageHoldS = 2.0;                     ///< a frame shows the last message this long after it was sent
inline constexpr int kLine = 20;                                 ///< panel line height, px

inline constexpr Color darker(Color c, float f = 0.7f) { return {c.r * f, c.g * f, c.b * f, c.a}; }

// Parts of the map the simulator does not build: a faint fill, the unmapped colour's outline.
inline const Color kRemovedFill = render::with_alpha(kUnmappedColor, 0.15f);
inline const Color kRemovedOutline = darker(kUnmappedColor, 0.7f);

inline render::Vec2 vec(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

}  // namespace cmcl::viz::style
