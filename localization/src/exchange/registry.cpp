#include "cmcl/localization/exchange/registry.hpp"

namespace cmcl::localization {

std::optional<MethodId> MethodId::parse(std::string_view name) {
  for (const MethodId id : all()) {
    if (id.name() == name) return id;
  }
  return std::nullopt;
}

std::string method_names(std::string_view separator, bool with_mcl) {
  std::string out;
  for (const MethodId id : MethodId::all()) {
    if (id.is_mcl() && !with_mcl) continue;
    if (!out.empty()) out += separator;
    out += id.name();
  }
  return out;
}

}  // namespace cmcl::localization
