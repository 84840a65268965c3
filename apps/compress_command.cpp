#include "cli.hpp"
#include "cmcl/core/csv.hpp"
#include "cmcl/core/output_file.hpp"
#include "commands.hpp"

#include <nlohmann/json.hpp>

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"
#include "cmcl/core/input_error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <numeric>
#include <sstream>

namespace cmcl::apps {
namespace {

/// Coordinates beyond this are refused: no map is so large, and squares of them stay finite.
constexpr double kMaxCoordinate = 1e6;
/// The exact MMD costs O(n^2) kernel evaluations; above this many input points it is estimated.
constexpr std::size_t kExactMmdPoints = 20000;

/// Points of a CSV file: `x,y` or `x,y,w` per line, an optional header line, '#' comments.
localization::ParticleSet read_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cmcl::InputError(path, "", "cannot open file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  localization::ParticleSet set;
  std::size_t columns = 0;
  for (const auto& [number, fields] : csv::parse(text, path, true)) {
    std::vector<double> values;
    bool numeric = true;
    for (const auto& f : fields) {
      try {
        std::size_t used = 0;
        values.push_back(std::stod(f, &used));
        numeric = numeric && used == f.size() && std::isfinite(values.back());
      } catch (const std::exception&) {
        numeric = false;
      }
    }
    if (!numeric) {
      if (set.size() == 0 && columns == 0) {  // a header line
        columns = fields.size();
        continue;
      }
      throw cmcl::InputError(path, number, "", "expected numbers x,y or x,y,w, got '" + csv::join(fields) + "'");
    }
    if (values.size() != 2 && values.size() != 3) {
      throw cmcl::InputError(path, number, "", "expected 2 or 3 columns (x,y or x,y,w), got " + std::to_string(values.size()));
    }
    if (values.size() == 3 && !(values[2] >= 0.0)) throw cmcl::InputError(path, number, "w", "expected a weight >= 0");
    for (std::size_t c = 0; c < 2; ++c) {
      if (!(std::abs(values[c]) <= kMaxCoordinate)) {
        throw cmcl::InputError(path, number, c == 0 ? "x" : "y", "expected a coordinate within +-1e6 m, got " + fields[c]);
      }
    }
    set.x.push_back(values[0]);
    set.y.push_back(values[1]);
    set.theta.push_back(0.0);
    set.weight.push_back(values.size() == 3 ? values[2] : 1.0);
  }
  if (set.size() == 0) throw cmcl::InputError(path, "", "no points");
  double total = 0.0;
  for (double w : set.weight) total += w;
  if (!(total > 0.0) || !std::isfinite(total)) throw cmcl::InputError(path, "w", "expected weights with a finite sum > 0");
  return set;
}

/// What --k means for each method that has it.
std::string k_help() {
  std::string out;
  for (const auto id : localization::MethodId::all()) {
    if (id.is_mcl() || id.info()->size_meaning.empty()) continue;
    out += (out.empty() ? "" : "; ") + std::string(id.name()) + ": " + std::string(id.info()->size_meaning);
  }
  return out;
}

}  // namespace

int compress_command(const std::vector<std::string>& argv) {
  Command command("cmcl compress POINTS.csv --method M -o OUT.csv [--seed S] [--k K] [--lambda2 L] [--message FILE]",
                  "Compresses a 2-D point set (CSV x,y or x,y,w; header optional) with an exchange method, writes\n"
                  "the representatives as OUT.csv (x,y,w) and prints one JSON line: method, n_in, n_out, bytes\n"
                  "(the encoded message), mmd (output with its weights against the input, Gaussian kernel\n"
                  "exp(-|x-y|^2 / L)) and compress_ms. M is one of:\n" +
                      methods_help(false));
  std::string points_file, method_name, out_path, mmd_mode = "auto";
  std::uint64_t seed = 0;
  int k = 0;
  double lambda2 = 1.0;
  command->add_option("POINTS.csv", points_file, "input points")->type_name("")->required();
  command->add_option("--method", method_name, "exchange method")->type_name("M")->required()->check(method_check(false));
  command->add_option("-o,--output", out_path, "output file")->type_name("OUT.csv")->required();
  std::string message_path;
  command->add_option("--message", message_path, "also write the encoded message, as sent (docs/messages.md)")->type_name("FILE");
  command->add_option("--seed", seed, "seed (default 0)")->type_name("S")->check(seed_check());
  auto* k_option = command->add_option("--k", k, "the method's size: " + k_help())->type_name("K")->check(CLI::Range(1, 1000000));
  command->add_option("--lambda2", lambda2, "kernel bandwidth lambda^2 for the MMD and Compress++, m^2 (default 1)")
      ->type_name("L")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--mmd", mmd_mode,
                   "auto (default): exact up to " + std::to_string(kExactMmdPoints) +
                       " input points, above that estimated on a seeded resample of that many; exact; skip")
      ->type_name("MODE")
      ->check(CLI::IsMember({"auto", "exact", "skip"}));
  return command.run(argv, [&] {
    const auto method = localization::MethodId::parse(method_name);
    if (*k_option && method->info()->size_meaning.empty()) throw UsageError("--k: " + method_name + " decides its own output size");
    const localization::ParticleSet input = read_points(points_file);

    const auto start = std::chrono::steady_clock::now();
    const auto message = localization::compress_point_set(*method, input, *k_option ? std::optional(k) : std::nullopt, lambda2, seed);
    const double compress_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const auto bytes = localization::encode_message(message);
    if (!message_path.empty()) cmcl::write_file(message_path, std::string(bytes.begin(), bytes.end()));

    const auto geometry = localization::message_geometry(message);
    const auto& points = geometry.points;
    const auto& weights = geometry.weights;
    std::string out = "x,y,w\n";
    char line[128];
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g\n", points[i].x(), points[i].y(), weights[i]);
      out += line;
    }
    cmcl::write_file(out_path, out);
    localization::PointSet2 p(static_cast<Eigen::Index>(points.size()), 2), q(static_cast<Eigen::Index>(input.size()), 2);
    for (std::size_t i = 0; i < points.size(); ++i) p.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    for (std::size_t i = 0; i < input.size(); ++i) q.row(static_cast<Eigen::Index>(i)) << input.x[i], input.y[i];
    std::vector<double> input_weights = input.weight;
    double total = 0.0;
    for (double w : input_weights) total += w;
    for (double& w : input_weights) w /= total;

    // The MMD, exact or estimated against a resample of the input drawn by weight (docs/cli.md).
    nlohmann::ordered_json mmd = nullptr;
    std::string mmd_kind = "skipped";
    if (mmd_mode == "exact" || (mmd_mode == "auto" && input.size() <= kExactMmdPoints)) {
      mmd = localization::mmd(p, weights, q, input_weights, lambda2);
      mmd_kind = "exact";
    } else if (mmd_mode == "auto") {
      Rng draw(derive_seed(seed, "mmd-resample"));
      std::vector<double> cumulative(input_weights.size());
      std::partial_sum(input_weights.begin(), input_weights.end(), cumulative.begin());
      localization::PointSet2 sample(static_cast<Eigen::Index>(kExactMmdPoints), 2);
      for (Eigen::Index i = 0; i < sample.rows(); ++i) {
        const double u = draw.uniform01() * cumulative.back();
        const auto at =
            std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()),
                                  cumulative.size() - 1);
        sample.row(i) = q.row(static_cast<Eigen::Index>(at));
      }
      mmd = localization::mmd(p, weights, sample, std::vector<double>(kExactMmdPoints, 1.0 / kExactMmdPoints), lambda2);
      mmd_kind = "estimate";
      std::cerr << "mmd: estimated on a resample of " << kExactMmdPoints << " of the " << input.size()
                << " input points (--mmd exact for the exact value)\n";
    }

    const nlohmann::ordered_json j = {{"method", method_name},     {"n_in", input.size()}, {"n_out", points.size()},
                                      {"bytes", bytes.size()},     {"mmd", mmd},           {"mmd_kind", mmd_kind},
                                      {"compress_ms", compress_ms}};
    std::cout << j.dump() << "\n";
    return 0;
  });
}

}  // namespace cmcl::apps
