// Writes one valid encoded message of each kind into a folder: the fuzzer's seed corpus.
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/util/digest.h"
#include "common/sim/model_config.h"
#include "common/net/wire_codec.h"

int main(int argc, char** argv) {
  using namespace bipedevo;
  if (argc != 2) {
    std::cerr << "usage: bipedevo-fuzz-seeds FOLDER\n";
    return 2;
  }
  const std::string model = nlohmann::json(ModelConfig{}).dump();
  const std::vector<std::pair<std::string, wire::Message>> seeds{
      {"hello", wire::Hello{.worker_id = "w", .build = "b", .capacity = 2, .threads = 1}},
      {"hello-null", wire::Hello{.worker_id = "n", .build = "b", .capacity = 64, .threads = 1, .null_evaluation = true}},
      {"request", wire::Request{.run_id = "r", .controller = "decoupled", .steps = 100, .model_json = model,
                                .settings_id = digest_hex(model),
                                .genomes = {{1, std::vector<double>(60, 0.5)}, {2, std::vector<double>(60, -0.5)}}}},
      {"request-known-settings", wire::Request{.run_id = "r", .controller = "decoupled", .steps = 100,
                                               .settings_id = digest_hex(model),
                                               .genomes = {{3, std::vector<double>(60, 0.25)}}}},
      {"result", wire::Result{.genome_id = 1, .fitness = 2.5, .steps = 100, .stop = "fell", .worker_id = "w"}},
      {"result-batch", wire::ResultBatch{{wire::Result{.genome_id = 1, .fitness = 2.5, .steps = 100, .stop = "fell"},
                                          wire::Result{.genome_id = 2, .error = "bad request: x"}}}},
      {"heartbeat", wire::Heartbeat{"w"}},
      {"progress", wire::ProgressRequest{true}},
      {"reject", wire::Reject{"x"}}};
  for (const auto& [name, message] : seeds) std::ofstream(std::string(argv[1]) + "/" + name) << wire::encode(message);
  return 0;
}
