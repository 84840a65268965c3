#pragma once
/// The exchange methods: one row each, in table order. This list is the only one; the CLI's
/// method names and help, the tables' columns, the wire's method tags and the message's payload
/// variant all come from it. A method is added here and in its own files (docs/exchange-methods.md);
/// or, without building the project, registered at run time (register_method below).

#include "cmcl/localization/exchange/compresspp.hpp"
#include "cmcl/localization/exchange/external.hpp"
#include "cmcl/localization/exchange/fox.hpp"
#include "cmcl/localization/exchange/gmm.hpp"
#include "cmcl/localization/exchange/kmeans.hpp"
#include "cmcl/localization/exchange/naive.hpp"
#include "cmcl/localization/exchange/prorok.hpp"
#include "cmcl/localization/exchange/thinning.hpp"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>

namespace cmcl::localization {

template <ExchangeMethodUnit... M>
struct MethodList {
  static constexpr std::size_t kCount = sizeof...(M);
  static constexpr std::array<MethodInfo, kCount> kInfo{M::kInfo...};
  using Configs = std::tuple<typename M::Config...>;

  /// Calls f(std::type_identity<M>{}) for every method, in table order.
  template <class F>
  static void for_each(F&& f) {
    (f(std::type_identity<M>{}), ...);
  }

  /// Calls f(std::type_identity<M>{}) for the method at `index` (< kCount).
  template <class F>
  static auto visit(std::size_t index, F&& f) {
    using Result = decltype(f(std::type_identity<std::tuple_element_t<0, std::tuple<M...>>>{}));
    std::optional<std::conditional_t<std::is_void_v<Result>, int, Result>> out;
    std::size_t i = 0;
    const auto try_one = [&]<class Method>(std::type_identity<Method> t) {
      if (i++ != index) return;
      if constexpr (std::is_void_v<Result>) {
        f(t), out.emplace(0);
      } else {
        out.emplace(f(t));
      }
    };
    (try_one(std::type_identity<M>{}), ...);
    if constexpr (!std::is_void_v<Result>) return std::move(*out);
  }
};

// clang-format off
using Methods = MethodList<
    Thinning,
    Naive,
    Fox,
    Prorok,
    KMeans,
    CompressPP,
    Gmm,
    ExternalPoints,
    ExternalMixture>;
// clang-format on

/// Every method's wire tag is its own and in [1, 63] (docs/messages.md: byte 3 of a message, plus
/// 128 for a reply and 64 for a stale variance), so that a message's tag names one method.
consteval bool wire_tags_are_unique(std::span<const MethodInfo> rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].codec_tag == 0 || rows[i].codec_tag >= 64) return false;
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      if (rows[i].codec_tag == rows[j].codec_tag) return false;
    }
  }
  return true;
}
static_assert(wire_tags_are_unique(Methods::kInfo), "two exchange methods share a wire tag (MethodInfo::codec_tag)");

/// A payload tagged with the method that made it: the alternatives of a message's variant.
template <class M>
struct MethodPayload {
  using Method = M;
  typename M::Payload value;
};

template <class List>
struct PayloadVariantOf;
template <class... M>
struct PayloadVariantOf<MethodList<M...>> {
  using type = std::variant<MethodPayload<M>...>;
};
using MessagePayload = PayloadVariantOf<Methods>::type;

/// The method a run uses: one of `Methods`, a method registered at run time (its family's row and
/// its registration) or single-robot MCL (no exchange).
class MethodId {
 public:
  /// Single-robot MCL.
  constexpr MethodId() = default;
  template <class M>
  static constexpr MethodId of() {
    MethodId id;
    std::size_t i = 0;
    for (const auto& info : Methods::kInfo) {
      if (info.name == M::kInfo.name) id.row_ = static_cast<int>(i);
      ++i;
    }
    return id;
  }
  /// "mcl" or a method's name, registered ones too; nothing when unknown.
  static std::optional<MethodId> parse(std::string_view name);
  /// Every method in table order, MCL first, then those registered at run time in their order.
  static std::vector<MethodId> all();

  bool is_mcl() const { return row_ < 0; }
  /// Registry row (a registered method's is its family's); only for a method (not MCL).
  std::size_t row() const { return static_cast<std::size_t>(row_); }
  std::string_view name() const { return is_mcl() ? std::string_view("mcl") : info()->name; }
  /// The registry row (a registered method's, with its name), or nothing for MCL.
  const MethodInfo* info() const;
  /// The registration of a method registered at run time; null for the others.
  const ExternalMethod* external() const;
  /// Calls f(std::type_identity<M>{}) for the method (a registered one's family); only for a
  /// method (not MCL).
  template <class F>
  auto visit(F&& f) const {
    return Methods::visit(row(), std::forward<F>(f));
  }
  friend bool operator==(MethodId, MethodId) = default;

 private:
  friend MethodId register_method(std::string, ExternalFamily, ExternalCompress, std::string);
  /// The method of the `index`-th registration.
  static MethodId registered(std::size_t index);
  int row_ = -1;
  int external_ = -1;  ///< index of the registration, or -1
};

/// Registers `compress` as the method `name` of `family` (exchange/external.hpp) and returns it:
/// a name of letters, digits, '_' or '-', at most 64 characters, not "mcl" nor a built-in
/// method's name. Registering a registered name again replaces its compression (its family and
/// summary stay). At most kMaxExternalMethods names. Thread-safe. Throws std::invalid_argument
/// saying what is wrong.
MethodId register_method(std::string name, ExternalFamily family, ExternalCompress compress, std::string summary = "");
inline constexpr std::size_t kMaxExternalMethods = 256;

/// "mcl naive thinning ..." with `separator` between names (MCL left out unless `with_mcl`).
std::string method_names(std::string_view separator = " ", bool with_mcl = true);

}  // namespace cmcl::localization
