#include "cli.hpp"
#include "commands.hpp"

#include <nlohmann/json.hpp>

#include "cmcl/world/map.hpp"
#include "cmcl/world/planner.hpp"
#include "cmcl/world/ros_map.hpp"

#include <iomanip>
#include <iostream>

namespace cmcl::apps {
namespace {

const OptionSpec kResolution{"--resolution", "R", "rasterize a vector world at R m per cell (default: its own)"};

world::Map load(const Args& args) {
  const double resolution = args.number("--resolution").value_or(0.0);
  if (args.value("--resolution") && !(resolution > 0.0)) throw UsageError("--resolution: expected a positive number");
  world::Map map = world::load_map(world::resolve_map_path(args.positional(0)), resolution);
  for (const auto& w : map.warnings) std::cerr << "warning: " << w << "\n";
  return map;
}

int info(const std::vector<std::string>& argv) {
  const CommandSpec spec{"cmcl map info MAP [--json] [--resolution R]",
                         "Loads a ROS map_server YAML or a cmcl-world file (or env1, env2, env3) and prints its size,\n"
                         "resolution, origin, free area and cell counts.",
                         {"MAP"},
                         {{"--json", "", "print one JSON object"}, kResolution}};
  return run_command(spec, argv, [](const Args& args) {
    const world::Map map = load(args);
    const auto& g = map.grid;
    const auto occupied = g.count(world::Cell::kOccupied);
    const auto unknown = g.count(world::Cell::kUnknown);
    const auto free = g.count(world::Cell::kFree);
    if (args.flag("--json")) {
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
  const CommandSpec spec{"cmcl map export MAP -o OUT.yaml [--resolution R]",
                         "Rasterizes MAP and writes it as a ROS map: OUT.yaml and OUT.pgm (map_saver values 0 / 205 / 254).",
                         {"MAP"},
                         {{"-o", "OUT.yaml", "output YAML path (required)"}, {"--output", "OUT.yaml", "same as -o"}, kResolution}};
  return run_command(spec, with_short_output_option(argv), [](const Args& a) {
    const auto out = a.value("--output");
    if (!out) throw UsageError("missing -o OUT.yaml");
    const world::Map map = load(a);
    const std::string pgm = world::save_ros_map(map.grid, *out);
    std::cout << "wrote " << *out << " and " << pgm << " (" << map.grid.width << " x " << map.grid.height << " cells)\n";
    return 0;
  });
}

int plan(const std::vector<std::string>& argv) {
  const CommandSpec spec{"cmcl map plan MAP --from X,Y --to X,Y [--clearance R] [--json]",
                         "Shortest path (A*, 8-connected, octile costs, no corner cutting) on the grid inflated by the\n"
                         "clearance radius; unknown and occupied cells block. Exit 1 when no path exists.",
                         {"MAP"},
                         {{"--from", "X,Y", "start, m (required)"},
                          {"--to", "X,Y", "goal, m (required)"},
                          {"--clearance", "R", "clearance radius, m (default 0.2, the robot's circumscribed radius)"},
                          {"--json", "", "print one JSON object"},
                          kResolution}};
  return run_command(spec, argv, [](const Args& args) {
    const auto from = args.pair("--from");
    const auto to = args.pair("--to");
    if (!from) throw UsageError("missing --from X,Y");
    if (!to) throw UsageError("missing --to X,Y");
    const double clearance = args.number("--clearance").value_or(0.2);
    if (clearance < 0.0) throw UsageError("--clearance: expected a radius >= 0");
    const world::Map map = load(args);
    const world::Traversability space(map.grid, clearance);
    const Eigen::Vector2d a(from->first, from->second), b(to->first, to->second);
    for (const auto& [name, p] : {std::pair{"--from", a}, std::pair{"--to", b}}) {
      if (!space.passable(p)) {
        std::cerr << "no path: " << name << " (" << p.x() << ", " << p.y() << ") is not in free space with clearance "
                  << clearance << " m\n";
        return 1;
      }
    }
    const auto path = world::plan_path(space, a, b);
    if (!path) {
      std::cerr << "no path from (" << a.x() << ", " << a.y() << ") to (" << b.x() << ", " << b.y() << ") with clearance "
                << clearance << " m\n";
      return 1;
    }
    if (args.flag("--json")) {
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
  static const char* kUsage =
      "usage: cmcl map <info|export|plan> ...\n\n"
      "  info MAP [--json]                       size, resolution, origin, free area, cell counts\n"
      "  export MAP -o OUT.yaml                  write a ROS map (YAML + PGM)\n"
      "  plan MAP --from X,Y --to X,Y [--json]   shortest path with clearance\n\n"
      "MAP is a ROS map_server YAML, a cmcl-world file, or env1, env2, env3. Each has --help.\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "info") return info(rest);
  if (args[0] == "export") return export_map(rest);
  if (args[0] == "plan") return plan(rest);
  std::cerr << "error: unknown map subcommand '" << args[0] << "'\n" << kUsage;
  return 2;
}

}  // namespace cmcl::apps
