#pragma once
/// The film options of `cmcl run` and `cmcl sim`: --frames, --video, --fps F, --speed X.

#include "cli.hpp"

#include "cmcl/viz/run_pictures.hpp"

namespace cmcl::apps {

/// Declares the options into `film`.
void add_film_options(Command& command, viz::FilmOptions& film);
/// A UsageError when fps is above the scenario's step rate or fps * speed above 1000.
void check_film_options(const viz::FilmOptions& film, int steps_per_second);

}  // namespace cmcl::apps
