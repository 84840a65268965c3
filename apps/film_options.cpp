#include "film_options.hpp"

namespace cmcl::apps {

std::vector<OptionSpec> film_option_specs() {
  return {{"--frames", "", "also write DIR/frames/NNNNNN.png, one frame every 1/F simulated seconds"},
          {"--video", "", "also write DIR/run.mp4 of the same frames (DIR/run.avi where MP4 cannot be written)"},
          {"--fps", "F", "frames per simulated second (default 10): floor(T * F) + 1 frames for a run of T s"},
          {"--speed", "X", "the video plays X times faster than real time, at F * X frames per second (default 1)"}};
}

viz::FilmOptions film_options(const Args& args, int steps_per_second) {
  viz::FilmOptions film;
  film.frames = args.flag("--frames");
  film.video = args.flag("--video");
  film.fps = args.number("--fps").value_or(10.0);
  film.speed = args.number("--speed").value_or(1.0);
  if (!(film.fps > 0.0) || film.fps > steps_per_second) {
    throw UsageError("--fps: expected more than 0 and at most the scenario's " + std::to_string(steps_per_second) + " steps per second");
  }
  if (!(film.speed > 0.0) || film.fps * film.speed > 1000.0) throw UsageError("--speed: expected more than 0, with F * X at most 1000");
  return film;
}

}  // namespace cmcl::apps
