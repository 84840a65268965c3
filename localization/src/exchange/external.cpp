#include "cmcl/localization/exchange/registry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

namespace cmcl::localization {
namespace {

/// The registrations, in order; never removed, so that a MethodId stays valid for the process.
struct Registrations {
  std::mutex writing;
  std::array<std::atomic<ExternalMethod*>, kMaxExternalMethods> slots{};
  std::atomic<std::size_t> count{0};
};
Registrations& registrations() {
  static Registrations r;
  return r;
}

/// Coordinates a payload may carry: those `cmcl compress` reads (docs/cli.md).
constexpr double kMaxCoordinate = 1e6;
/// Elements of one payload: what the wire's count may say (docs/messages.md).
constexpr std::size_t kMaxElements = std::size_t{1} << 22;

bool valid_coordinate(float v) { return std::isfinite(v) && std::abs(v) <= kMaxCoordinate; }

/// The registered compression of `input`, its payload checked to be of `family` and of a size the wire carries.
template <class Payload>
Payload compress_external(const CompressInput& input, int budget, Rng& rng, ExternalFamily family) {
  if (input.external == nullptr || input.external->family != family) {
    throw std::logic_error("a family of registered methods compresses only for a registered method of it");
  }
  const ExternalMethod& method = *input.external;
  const auto compress = method.compress.load();
  ExternalPayload payload = (*compress)(input.hypotheses, budget, rng);
  Payload* out = std::get_if<Payload>(&payload);
  if (out == nullptr) throw ExternalMethodError(method.name, "returned a payload of the other family");
  return std::move(*out);
}

}  // namespace

PointPayload ExternalPoints::compress(const CompressInput& input, const Config& config, Rng& rng) {
  PointPayload p = compress_external<PointPayload>(input, config.k, rng, ExternalFamily::kPoints);
  const std::string& name = input.external->name;
  if (p.points.empty() || p.points.size() > kMaxElements) {
    throw ExternalMethodError(name, "returned " + std::to_string(p.points.size()) + " points; expected 1 to 2^22");
  }
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!valid_coordinate(p.points[i].x()) || !valid_coordinate(p.points[i].y())) {
      throw ExternalMethodError(name, "point " + std::to_string(i) + " is not finite or beyond +-1e6 m");
    }
  }
  return p;
}

GaussianMixturePayload ExternalMixture::compress(const CompressInput& input, const Config& config, Rng& rng) {
  GaussianMixturePayload p = compress_external<GaussianMixturePayload>(input, config.k, rng, ExternalFamily::kMixture);
  const std::string& name = input.external->name;
  if (p.clusters.empty() || p.clusters.size() > kMaxElements) {
    throw ExternalMethodError(name, "returned " + std::to_string(p.clusters.size()) + " components; expected 1 to 2^22");
  }
  double total = 0.0;
  for (std::size_t i = 0; i < p.clusters.size(); ++i) {
    const GaussianCluster& c = p.clusters[i];
    const auto fail = [&](const char* problem) { return ExternalMethodError(name, "component " + std::to_string(i) + ": " + problem); };
    if (!valid_coordinate(c.mean_m.x()) || !valid_coordinate(c.mean_m.y())) throw fail("mean not finite or beyond +-1e6 m");
    if (!std::isfinite(c.weight) || !c.covariance_m2.allFinite()) throw fail("weight or covariance not finite");
    // The codec's own rule: a message that breaks it would not decode.
    if (!valid_component(c)) throw fail("weight below 0 or covariance not positive semi-definite");
    total += c.weight;
  }
  if (!(total > 0.0)) throw ExternalMethodError(name, "returned weights that sum to 0");
  return p;
}

MethodId register_method(std::string name, ExternalFamily family, ExternalCompress compress, std::string summary) {
  const auto refuse = [&](const std::string& why) { throw std::invalid_argument("register_method: '" + name + "': " + why); };
  if (!compress) refuse("no compression given");
  const bool name_ok = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!name_ok) refuse("expected 1 to 64 letters, digits, '_' or '-'");
  if (name == "mcl") refuse("the name of single-robot MCL");
  for (const auto& info : Methods::kInfo) {
    if (!info.external && info.name == name) refuse("the name of a built-in method");
  }
  auto shared = std::make_shared<const ExternalCompress>(std::move(compress));
  Registrations& r = registrations();
  const std::lock_guard lock(r.writing);
  const std::size_t count = r.count.load();
  for (std::size_t i = 0; i < count; ++i) {
    ExternalMethod& known = *r.slots[i].load();
    if (known.name != name) continue;
    if (known.family != family) refuse("registered with the other family; a name keeps its family");
    known.compress.store(std::move(shared));
    return MethodId::registered(i);
  }
  if (count == kMaxExternalMethods) refuse("no more than " + std::to_string(kMaxExternalMethods) + " methods can be registered");
  auto* method = new ExternalMethod;  // lives as long as the process: MethodIds refer to it
  method->name = std::move(name);
  method->family = family;
  method->summary = summary.empty() ? "registered at run time" : std::move(summary);
  method->info = family == ExternalFamily::kPoints ? ExternalPoints::kInfo : ExternalMixture::kInfo;
  method->info.name = method->name;
  method->info.summary = method->summary;
  method->compress.store(std::move(shared));
  r.slots[count].store(method);
  r.count.store(count + 1);
  return MethodId::registered(count);
}

MethodId MethodId::registered(std::size_t index) {
  MethodId id = registrations().slots[index].load()->family == ExternalFamily::kPoints ? of<ExternalPoints>() : of<ExternalMixture>();
  id.external_ = static_cast<int>(index);
  return id;
}

const ExternalMethod* MethodId::external() const {
  return external_ < 0 ? nullptr : registrations().slots[static_cast<std::size_t>(external_)].load();
}

const MethodInfo* MethodId::info() const {
  if (is_mcl()) return nullptr;
  if (const ExternalMethod* e = external()) return &e->info;
  return &Methods::kInfo[row()];
}

std::vector<MethodId> MethodId::all() {
  std::vector<MethodId> out{MethodId()};
  for (std::size_t i = 0; i < Methods::kCount; ++i) {
    if (Methods::kInfo[i].external) continue;
    MethodId id;
    id.row_ = static_cast<int>(i);
    out.push_back(id);
  }
  const std::size_t registered = registrations().count.load();
  for (std::size_t i = 0; i < registered; ++i) out.push_back(MethodId::registered(i));
  return out;
}

}  // namespace cmcl::localization
