#include "cli.hpp"

#include "cmcl/localization/exchange/registry.hpp"
#include "cmcl/core/input_error.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace cmcl::apps {
namespace {

/// CLI11's help with cmcl's usage line in place of CLI11's own.
class UsageFormatter final : public CLI::Formatter {
 public:
  explicit UsageFormatter(std::string usage) : usage_(std::move(usage)) { column_width(26); }
  std::string make_usage(const CLI::App*, std::string) const override { return "usage: " + usage_ + "\n\n"; }
  /// Usage first, then what the command does, then its arguments.
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    return make_usage(app, name) + make_description(app) + make_positionals(app) + make_groups(app, mode);
  }

 private:
  std::string usage_;
};

thread_local bool errors_thrown = false;

}  // namespace

ErrorsThrown::ErrorsThrown() : outer_(errors_thrown) { errors_thrown = true; }
ErrorsThrown::~ErrorsThrown() { errors_thrown = outer_; }
bool ErrorsThrown::active() { return errors_thrown; }

Command::Command(std::string usage, std::string description) : usage_(std::move(usage)), app_(std::move(description)) {
  app_.formatter(std::make_shared<UsageFormatter>(usage_));
  app_.option_defaults()->disable_flag_override();  // a flag takes no value: --frames=1 is a usage error
  app_.get_formatter()->label("OPTIONS", "options");
  app_.get_formatter()->label("REQUIRED", "(required)");
}

CLI::Option* Command::add_output_dir(std::filesystem::path& dir, bool body_creates_it) {
  output_dir_ = &dir;
  body_creates_output_dir_ = body_creates_it;
  return app_.add_option("-o,--output", dir, "output folder")->type_name("DIR")->required();
}

int Command::run(const std::vector<std::string>& argv, const std::function<int()>& body) {
  try {
    try {
      std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 takes them last first
      app_.parse(reversed);
    } catch (const CLI::CallForHelp&) {
      std::cout << app_.help();
      return 0;
    } catch (const CLI::ParseError& e) {
      throw UsageError(e.what());
    }
    if (output_dir_ && !body_creates_output_dir_) {
      std::error_code error;
      std::filesystem::create_directories(*output_dir_, error);
      if (error || !std::filesystem::is_directory(*output_dir_)) {
        throw cmcl::InputError(output_dir_->string(), "-o", "cannot create the output folder: " + error.message());
      }
      if (::access(output_dir_->c_str(), W_OK | X_OK) != 0) {
        throw cmcl::InputError(output_dir_->string(), "-o", std::string("cannot write into the output folder: ") + std::strerror(errno));
      }
    }
    return body();
  } catch (...) {
    if (errors_thrown) throw;
    return report_error();
  }
}

int Command::report_error() const {
  try {
    throw;
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\nusage: " << usage_ << "\n(see --help)\n";
    return 2;
  } catch (const cmcl::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the system refuses (too long, a file where a folder is expected): bad input.
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

const CLI::Validator& seed_check() {
  static const CLI::Validator check(
      [](const std::string& value) {
        const bool digits = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
        return digits ? std::string() : "expected a non-negative integer seed, got '" + value + "'";
      },
      "");
  return check;
}

CLI::Validator method_check(bool with_mcl) {
  return CLI::Validator(
      [with_mcl](const std::string& value) {
        const auto method = localization::MethodId::parse(value);
        if (method && (with_mcl || !method->is_mcl())) return std::string();
        return "expected one of " + localization::method_names(" ", with_mcl) + ", got '" + value + "'";
      },
      "");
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
