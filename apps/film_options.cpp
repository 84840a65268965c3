#include "film_options.hpp"

namespace cmcl::apps {

void add_film_options(Command& command, viz::FilmOptions& film) {
  command->add_flag("--frames", film.frames, "also write DIR/frames/NNNNNN.png, one frame every 1/F simulated seconds");
  command->add_flag("--video", film.video, "also write DIR/run.mp4 of the same frames (DIR/run.avi where MP4 cannot be written)");
  command->add_option("--fps", film.fps, "frames per simulated second (default 10): floor(T * F) + 1 frames for a run of T s")
      ->type_name("F")
      ->check(CLI::PositiveNumber);
  command->add_option("--speed", film.speed, "the video plays X times faster than real time, at F * X frames per second (default 1)")
      ->type_name("X")
      ->check(CLI::PositiveNumber);
}

void check_film_options(const viz::FilmOptions& film, int steps_per_second) {
  if (film.fps > steps_per_second) {
    throw UsageError("--fps: expected more than 0 and at most the scenario's " + std::to_string(steps_per_second) + " steps per second");
  }
  if (film.fps * film.speed > 1000.0) throw UsageError("--speed: expected more than 0, with F * X at most 1000");
}

}  // namespace cmcl::apps
