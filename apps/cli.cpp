#include "cli.hpp"

#include "cmcl/localization/exchange/registry.hpp"

#include "cmcl/world/map_error.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

namespace cmcl::apps {

std::string CommandSpec::help_text() const {
  std::ostringstream out;
  out << "usage: " << usage << "\n\n" << summary << "\n";
  if (!options.empty()) {
    out << "\noptions:\n";
    for (const auto& o : options) {
      std::string left = "  " + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
      if (left.size() < 24) left.resize(24, ' ');
      out << left << " " << o.help << "\n";
    }
  }
  out << "  --help                 show this help\n";
  return out.str();
}

Args::Args(const CommandSpec& spec, const std::vector<std::string>& argv) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      return;
    }
    if (a.rfind("--", 0) == 0) {
      std::string name = a;
      std::optional<std::string> inline_value;
      if (const auto eq = a.find('='); eq != std::string::npos) {
        name = a.substr(0, eq);
        inline_value = a.substr(eq + 1);
      }
      const OptionSpec* option = nullptr;
      for (const auto& o : spec.options) {
        if (o.name == name) option = &o;
      }
      if (!option) throw UsageError("unknown option " + name);
      if (option->value_name.empty()) {
        if (inline_value) throw UsageError(name + " takes no value");
        values_[name] = "";
      } else if (inline_value) {
        values_[name] = *inline_value;
      } else {
        if (i + 1 >= argv.size()) throw UsageError(name + " needs a value " + option->value_name);
        values_[name] = argv[++i];
      }
    } else {
      positionals_.push_back(a);
    }
  }
  if (positionals_.size() < spec.positionals.size()) {
    throw UsageError("missing argument " + spec.positionals[positionals_.size()]);
  }
  if (positionals_.size() > spec.positionals.size()) throw UsageError("unexpected argument '" + positionals_.back() + "'");
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

std::optional<double> Args::number(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used == v->size()) return d;
  } catch (const std::exception&) {
  }
  throw UsageError(name + ": expected a number, got '" + *v + "'");
}

std::optional<long long> Args::integer(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  try {
    std::size_t used = 0;
    const long long i = std::stoll(*v, &used);
    if (used == v->size()) return i;
  } catch (const std::exception&) {
  }
  throw UsageError(name + ": expected an integer, got '" + *v + "'");
}

std::optional<std::uint64_t> Args::seed(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  try {
    std::size_t used = 0;
    if (!v->empty() && (*v)[0] != '-') {
      const unsigned long long s = std::stoull(*v, &used);
      if (used == v->size()) return s;
    }
  } catch (const std::exception&) {
  }
  throw UsageError(name + ": expected a non-negative integer seed, got '" + *v + "'");
}

std::optional<std::pair<double, double>> Args::pair(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  const auto comma = v->find(',');
  try {
    if (comma != std::string::npos) {
      std::size_t used_x = 0, used_y = 0;
      const std::string xs = v->substr(0, comma), ys = v->substr(comma + 1);
      const double x = std::stod(xs, &used_x);
      const double y = std::stod(ys, &used_y);
      if (used_x == xs.size() && used_y == ys.size()) return std::pair{x, y};
    }
  } catch (const std::exception&) {
  }
  throw UsageError(name + ": expected X,Y (two numbers, comma-separated), got '" + *v + "'");
}

std::filesystem::path prepare_output_dir(const Args& args) {
  const auto out = args.value("--output");
  if (!out) throw UsageError("missing -o DIR");
  std::error_code error;
  std::filesystem::create_directories(*out, error);
  if (error || !std::filesystem::is_directory(*out)) {
    throw world::InputError(*out, "-o", "cannot create the output folder: " + error.message());
  }
  return *out;
}

std::vector<std::string> with_short_output_option(std::vector<std::string> args) {
  for (auto& a : args) {
    if (a == "-o") a = "--output";
  }
  return args;
}

int run_command(const CommandSpec& spec, const std::vector<std::string>& argv, const std::function<int(const Args&)>& body) {
  try {
    const Args args(spec, argv);
    if (args.help()) {
      std::cout << spec.help_text();
      return 0;
    }
    return body(args);
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\nusage: " << spec.usage << "\n(see --help)\n";
    return 2;
  } catch (const world::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

std::string methods_help(bool with_mcl) {
  std::string out;
  if (with_mcl) out += "  mcl          single-robot MCL: nothing is sent\n";
  for (const auto id : localization::MethodId::all()) {
    if (id.is_mcl()) continue;
    std::string name(id.name());
    name.resize(std::max<std::size_t>(name.size() + 1, 12), ' ');
    out += "  " + name + " " + std::string(id.info()->summary) + "\n";
  }
  return out;
}

}  // namespace cmcl::apps
