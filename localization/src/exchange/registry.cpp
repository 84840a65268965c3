#include "cmcl/localization/exchange/registry.hpp"

namespace cmcl::localization {

std::optional<MethodId> MethodId::parse(std::string_view name) {
  for (const MethodId id : all()) {
    if (id.name() == name) return id;
  }
  return std::nullopt;
}

std::vector<MethodId> MethodId::all() {
  std::vector<MethodId> out{MethodId()};
  for (std::size_t i = 0; i < Methods::kCount; ++i) {
    MethodId id;
    id.row_ = static_cast<int>(i);
    out.push_back(id);
  }
  return out;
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
