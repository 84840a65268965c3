#pragma once
/// The film options of `cmcl run` and `cmcl sim`: --frames, --video, --fps F, --speed X.

#include "cli.hpp"

#include "cmcl/viz/run_pictures.hpp"

#include <vector>

namespace cmcl::apps {

/// The options, for a command's help.
std::vector<OptionSpec> film_option_specs();
/// Their values; a UsageError when fps is not in (0, steps_per_second] or speed is not positive.
viz::FilmOptions film_options(const Args& args, int steps_per_second);

}  // namespace cmcl::apps
