// Writes one valid encoded message of each kind into a folder: the fuzzer's seed corpus.
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/model_config.h"
#include "common/wire_codec.h"

int main(int argc, char** argv) {
  using namespace bipedevo;
  if (argc != 2) {
    std::cerr << "usage: bipedevo-fuzz-seeds FOLDER\n";
    return 2;
  }
  const std::string model = nlohmann::json(ModelConfig{}).dump();
  const std::vector<std::pair<std::string, wire::Message>> seeds{
      {"hello", wire::Hello{.worker_id = "w", .build = "b", .capacity = 2, .threads = 1}},
      {"request", wire::Request{.run_id = "r", .genome_id = 1, .controller = "decoupled",
                                .genes = std::vector<double>(60, 0.5), .steps = 100, .model_json = model}},
      {"result", wire::Result{.genome_id = 1, .fitness = 2.5, .steps = 100, .stop = "fell", .worker_id = "w"}},
      {"heartbeat", wire::Heartbeat{"w"}},
      {"progress", wire::ProgressRequest{true}},
      {"reject", wire::Reject{"x"}}};
  for (const auto& [name, message] : seeds) std::ofstream(std::string(argv[1]) + "/" + name) << wire::encode(message);
  return 0;
}
