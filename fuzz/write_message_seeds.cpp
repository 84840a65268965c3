// Writes one real exchange message of every method, encoded, as DIR/<method>.bin: the seed corpus
// of the message fuzz target (fuzz/README.md). Usage: write_message_seeds DIR
#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace cmcl::localization;
  if (argc != 2) {
    std::cerr << "usage: write_message_seeds DIR\n";
    return 2;
  }
  // An observer belief in two clusters with uneven weights, small enough for small seeds.
  Rng rng(5);
  ParticleSet observer(240);
  for (std::size_t i = 0; i < observer.size(); ++i) {
    const bool left = i % 3 == 0;
    observer.set(i, {(left ? -2.0 : 1.5) + 0.3 * rng.normal(), 0.5 + 0.4 * rng.normal(), (left ? 0.3 : -0.5) + 0.1 * rng.normal()});
    observer.weight[i] = 0.5 + rng.uniform01();
  }
  observer.normalize();
  const ExchangeConfig config;
  std::filesystem::create_directories(argv[1]);
  for (const MethodId method : MethodId::all()) {
    if (method.is_mcl()) continue;
    const ExchangeMessage message = compress_belief(method, observer, 1.8, 0.2, 0, 1, 12.5, config, rng);
    const auto bytes = encode_message(message);
    const auto path = std::filesystem::path(argv[1]) / (std::string(method.name()) + ".bin");
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::cerr << path.string() << ": cannot write\n";
      return 1;
    }
    std::cout << path.string() << ": " << bytes.size() << " bytes\n";
  }
  return 0;
}
