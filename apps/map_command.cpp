#include "cli.hpp"
#include "commands.hpp"
#include "dispatch.hpp"

#include <nlohmann/json.hpp>

#include "cmcl/world/map.hpp"
#include "cmcl/world/planner.hpp"
#include "cmcl/world/ros_map.hpp"

#include <iomanip>
#include <iostream>

namespace cmcl::apps {
namespace {

/// MAP and --resolution R, which every map subcommand takes.
struct MapArguments {
  std::string map;
  double resolution = 0.0;  ///< 0: the map's own
  void add_to(Command& command) {
    command->add_option("MAP", map, "a ROS map_server YAML, a cmcl-world file, or env1, env2, env3")->type_name("")->required();
    command->add_option("--resolution", resolution, "rasterize a vector world at R m per cell (default: its own)")
        ->type_name("R")
        ->check(CLI::PositiveNumber);
  }
  world::Map load() const {
    world::Map loaded = world::load_map(world::resolve_map_path(map), resolution);
    for (const auto& w : loaded.warnings) std::cerr << "warning: " << w << "\n";
    return loaded;
  }
};

int info(const std::vector<std::string>& argv) {
  Command command("cmcl map info MAP [--json] [--resolution R]",
                  "Loads a ROS map_server YAML or a cmcl-world file (or env1, env2, env3) and prints its size,\n"
                  "resolution, origin, free area and cell counts.");
  MapArguments arguments;
  bool json = false;
  arguments.add_to(command);
  command->add_flag("--json", json, "print one JSON object");
  return command.run(argv, [&] {
    const world::Map map = arguments.load();
    const auto& g = map.grid;
    const auto occupied = g.count(world::Cell::kOccupied);
    const auto unknown = g.count(world::Cell::kUnknown);
    const auto free = g.count(world::Cell::kFree);
    if (json) {
      const nlohmann::ordered_json j = {{"file", map.path},
                                        {"kind", map.vector ? "cmcl-world" : "ros"},
                                        {"width", g.width},
                                        {"height", g.height},
                                        {"resolution", g.resolution_m},
                                        {"origin", {g.origin_m.x(), g.origin_m.y(), 0.0}},
                                        {"free_area_m2", g.free_area_m2()},
                                        {"free_cells", free},
                                        {"occupied_cells", occupied},
                                        {"unknown_cells", unknown},
                                        {"other_cells", g.size() - free - occupied - unknown}};
      std::cout << j.dump() << "\n";
    } else {
      std::cout << std::fixed << std::setprecision(3) << map.path << " (" << (map.vector ? "cmcl-world" : "ROS map") << ")\n"
                << "  size        " << g.width << " x " << g.height << " cells, " << g.width * g.resolution_m << " x "
                << g.height * g.resolution_m << " m\n"
                << "  resolution  " << g.resolution_m << " m\n"
                << "  origin      [" << g.origin_m.x() << ", " << g.origin_m.y() << ", 0]\n"
                << "  free        " << free << " cells, " << std::setprecision(2) << g.free_area_m2() << " m^2\n"
                << "  occupied    " << occupied << " cells\n"
                << "  unknown     " << unknown << " cells\n";
    }
    return 0;
  });
}

int export_map(const std::vector<std::string>& argv) {
  Command command("cmcl map export MAP -o OUT.yaml [--resolution R]",
                  "Rasterizes MAP and writes it as a ROS map: OUT.yaml and OUT.pgm (map_saver values 0 / 205 / 254).");
  MapArguments arguments;
  std::string out;
  arguments.add_to(command);
  command->add_option("-o,--output", out, "output YAML path")->type_name("OUT.yaml")->required();
  return command.run(argv, [&] {
    const world::Map map = arguments.load();
    const std::string pgm = world::save_ros_map(map.grid, out);
    std::cout << "wrote " << out << " and " << pgm << " (" << map.grid.width << " x " << map.grid.height << " cells)\n";
    return 0;
  });
}

int plan(const std::vector<std::string>& argv) {
  Command command("cmcl map plan MAP --from X,Y --to X,Y [--clearance R] [--json]",
                  "Shortest path (A*, 8-connected, octile costs, no corner cutting) on the grid inflated by the\n"
                  "clearance radius; unknown and occupied cells block. Exit 1 when no path exists.");
  MapArguments arguments;
  std::pair<double, double> from, to;
  double clearance = 0.2;
  bool json = false;
  arguments.add_to(command);
  command->add_option("--from", from, "start, m")->type_name("X,Y")->delimiter(',')->required();
  command->add_option("--to", to, "goal, m")->type_name("X,Y")->delimiter(',')->required();
  command->add_option("--clearance", clearance, "clearance radius, m (default 0.2, the robot's circumscribed radius)")
      ->type_name("R")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--json", json, "print one JSON object");
  return command.run(argv, [&] {
    const world::Map map = arguments.load();
    const world::Traversability space(map.grid, clearance);
    const Eigen::Vector2d a(from.first, from.second), b(to.first, to.second);
    for (const auto& [name, p] : {std::pair{"--from", a}, std::pair{"--to", b}}) {
      if (!space.passable(p)) {
        std::cerr << "no path: " << name << " (" << p.x() << ", " << p.y() << ") is not in free space with clearance " << clearance
                  << " m\n";
        return 1;
      }
    }
    const auto path = world::plan_path(space, a, b);
    if (!path) {
      std::cerr << "no path from (" << a.x() << ", " << a.y() << ") to (" << b.x() << ", " << b.y() << ") with clearance " << clearance
                << " m\n";
      return 1;
    }
    if (json) {
      nlohmann::ordered_json waypoints = nlohmann::ordered_json::array();
      for (const auto& w : path->waypoints_m) waypoints.push_back({w.x(), w.y()});
      const nlohmann::ordered_json j = {{"length_m", path->length_m}, {"cells", path->cells}, {"waypoints", waypoints}};
      std::cout << j.dump() << "\n";
    } else {
      std::cout << std::fixed << std::setprecision(3) << "length " << path->length_m << " m, " << path->waypoints_m.size()
                << " waypoints\n";
      for (const auto& w : path->waypoints_m) std::cout << "  " << w.x() << ", " << w.y() << "\n";
    }
    return 0;
  });
}

}  // namespace

int map_command(const std::vector<std::string>& args) {
  static constexpr Subcommand kSubcommands[] = {
      {"info", "info MAP [--json]                       size, resolution, origin, free area, cell counts", info},
      {"export", "export MAP -o OUT.yaml                  write a ROS map (YAML + PGM)", export_map},
      {"plan", "plan MAP --from X,Y --to X,Y [--json]   shortest path with clearance", plan},
  };
  return dispatch({"cmcl map", "MAP is a ROS map_server YAML, a cmcl-world file, or env1, env2, env3. Each has --help.\n", kSubcommands},
                  args);
}

}  // namespace cmcl::apps
