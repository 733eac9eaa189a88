// A hostile peer for the fault tests. Against a master (--master ENDPOINT) it sends truncated,
// garbage, oversized, wrong-version, bodiless, multi-frame, out-of-order, unknown-genome and
// NaN-fitness messages, answers leased work with lies, and floods; against a worker
// (--worker-bind ENDPOINT) it plays a master sending malformed and invalid requests, then one
// valid request that must still be answered (with the gait descriptors it asks for). Prints a JSON summary; exits 1 if a check fails.
#include <chrono>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/util/digest.h"
#include "common/sim/evaluation.h"
#include "common/sim/model_config.h"
#include "common/net/wire_codec.h"

namespace {

using namespace bipedevo;
using namespace std::chrono_literals;

// Envelope{protocol_version: 1, heartbeat: {worker_id: "x"}} written by hand (version 1 is gone).
const std::string kWrongVersion{"\x08\x01\x2a\x03\x0a\x01x", 7};
// Envelope{protocol_version: 2} with no body.
const std::string kNoBody{"\x08\x02", 2};

zmq::socket_t dealer(zmq::context_t& context, const std::string& endpoint) {
  zmq::socket_t s(context, zmq::socket_type::dealer);
  s.set(zmq::sockopt::linger, 0);
  s.connect(endpoint);
  return s;
}

void send(zmq::socket_t& s, const std::string& bytes) { s.send(zmq::buffer(bytes), zmq::send_flags::dontwait); }

std::vector<wire::Message> drain(zmq::socket_t& s, std::chrono::milliseconds wait) {
  std::vector<wire::Message> got;
  const auto until = std::chrono::steady_clock::now() + wait;
  while (std::chrono::steady_clock::now() < until) {
    std::vector<zmq::pollitem_t> items{{s.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 50ms);
    zmq::message_t m;
    while (s.recv(m, zmq::recv_flags::dontwait)) {
      if (auto d = wire::decode(m.to_string_view()); d.value) got.push_back(*d.value);
    }
  }
  return got;
}

int attack_master(const std::string& endpoint, int flood) {
  zmq::context_t context;
  nlohmann::json sent;
  {
    // Strangers: nothing of this may be taken for a worker.
    auto s = dealer(context, endpoint);
    send(s, "\xde\xad\xbe\xef garbage");
    const std::string hello = wire::encode(wire::Hello{.worker_id = "rogue", .capacity = 2});
    send(s, hello.substr(0, hello.size() / 2));
    send(s, std::string(100'000, 'x'));
    send(s, kWrongVersion);
    send(s, kNoBody);
    send(s, wire::encode(wire::Result{.genome_id = 1, .fitness = 99, .steps = 10, .stop = "completed"}));
    zmq::message_t frames[] = {zmq::message_t(std::string("a")), zmq::message_t(std::string("b"))};
    zmq::send_multipart(s, frames);
    sent = {{"garbage", 1}, {"truncated", 1}, {"oversized", 1}, {"wrong_version", 1}, {"no_body", 1},
            {"result_before_hello", 1}, {"multi_frame", 1}};
    auto replies = drain(s, 300ms);
    int rejects = 0;
    for (const auto& m : replies) rejects += std::holds_alternative<wire::Reject>(m);
    sent["rejects_received"] = rejects;
    if (rejects < 1) {
      std::cerr << "rogue: no Reject for a result sent before hello\n";
      return 1;
    }
  }
  {
    // A worker that says hello, then lies: NaN fitness, impossible steps, unknown genomes. It
    // heartbeats and lies about every lease it gets until the master drops it (its next heartbeat
    // is then answered with a Reject): leases come only while a generation's queue is longer than
    // the real workers' credit, so how many arrive in a given time is up to the schedule.
    auto s = dealer(context, endpoint);
    send(s, wire::encode(wire::Hello{.worker_id = "liar", .capacity = 4}));
    send(s, wire::encode(wire::Result{.genome_id = 987654321, .fitness = 1, .steps = 5, .stop = "fell"}));
    send(s, wire::encode(wire::Request{.genomes = {{3, {}}}}));  // a request, to a master
    int lies = 0;
    bool dropped = false;
    const auto until = std::chrono::steady_clock::now() + 30s;
    while (!dropped && std::chrono::steady_clock::now() < until) {
      for (const auto& m : drain(s, 100ms)) {
        dropped = dropped || std::holds_alternative<wire::Reject>(m);
        const auto* r = std::get_if<wire::Request>(&m);
        if (r == nullptr) continue;
        for (const wire::Genome& g : r->genomes) {
          // NaN does not pass the codec; then a fitness with impossible steps; then an unknown stop.
          std::string nan_result = wire::encode(wire::Result{.genome_id = g.genome_id, .fitness = 0.0 / 0.0,
                                                             .steps = 5, .stop = "fell"});
          send(s, nan_result);
          send(s, wire::encode(wire::ResultBatch{{wire::Result{.genome_id = g.genome_id, .fitness = 1e6,
                                                               .steps = 999999999, .stop = "completed"},
                                                  wire::Result{.genome_id = g.genome_id, .fitness = 1e6, .steps = 5,
                                                               .stop = "flew"}}}));
          lies += 3;
        }
      }
      send(s, wire::encode(wire::Heartbeat{"liar"}));
    }
    if (!dropped) {
      std::cerr << "rogue: the lying worker was not dropped within 30 s (" << lies << " lies sent)\n";
      return 1;
    }
    sent["lies_to_leases"] = lies;
    sent["unknown_genome"] = 1;
    sent["request_to_master"] = 1;
  }
  {
    // A 2 MB message (closed by the transport) and a flood of garbage from one peer.
    auto s = dealer(context, endpoint);
    send(s, std::string(2 << 20, 'y'));
    auto f = dealer(context, endpoint);
    for (int i = 0; i < flood; ++i) {
      send(f, "flood " + std::to_string(i));
      if (i % 1000 == 0) std::this_thread::sleep_for(1ms);
    }
    sent["transport_oversized"] = 1;
    sent["flood"] = flood;
    std::this_thread::sleep_for(300ms);
  }
  std::cout << sent.dump() << "\n";
  return 0;
}

// A worker that speaks the protocol perfectly and lies: every fitness it returns is 42.
int lie(const std::string& endpoint, int seconds) {
  zmq::context_t context;
  auto s = dealer(context, endpoint);
  send(s, wire::encode(wire::Hello{.worker_id = "liar-host:1:1", .capacity = 4}));
  int lies = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  auto last_heartbeat = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < until) {
    for (const auto& m : drain(s, 50ms)) {
      const auto* r = std::get_if<wire::Request>(&m);
      if (r == nullptr) continue;
      for (const wire::Genome& g : r->genomes) {
        send(s, wire::encode(wire::Result{.genome_id = g.genome_id, .fitness = 42.0, .steps = r->steps,
                                          .stop = "completed", .worker_id = "liar-host:1:1"}));
        ++lies;
      }
    }
    if (std::chrono::steady_clock::now() - last_heartbeat > 100ms) {
      send(s, wire::encode(wire::Heartbeat{"liar-host:1:1"}));
      last_heartbeat = std::chrono::steady_clock::now();
    }
  }
  std::cout << nlohmann::json{{"lies", lies}}.dump() << "\n";
  return 0;
}

int attack_worker(const std::string& endpoint) {
  zmq::context_t context;
  zmq::socket_t router(context, zmq::socket_type::router);
  router.set(zmq::sockopt::linger, 0);
  router.bind(endpoint);
  std::string identity;
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (identity.empty() && std::chrono::steady_clock::now() < until) {
    std::vector<zmq::message_t> frames;
    std::vector<zmq::pollitem_t> items{{router.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 100ms);
    if (zmq::recv_multipart(router, std::back_inserter(frames), zmq::recv_flags::dontwait) && frames.size() == 2) {
      if (auto d = wire::decode(frames[1].to_string_view()); d.value && std::holds_alternative<wire::Hello>(*d.value)) {
        identity = frames[0].to_string();
      }
    }
  }
  if (identity.empty()) {
    std::cerr << "rogue: no worker said hello\n";
    return 1;
  }
  auto to_worker = [&](const std::string& bytes) {
    zmq::message_t frames[] = {zmq::message_t(identity), zmq::message_t(bytes)};
    zmq::send_multipart(router, frames);
  };
  const std::string model = nlohmann::json(ModelConfig{}).dump();
  auto request = [&](std::uint64_t id, std::vector<double> genes, std::string controller = "decoupled",
                     std::uint32_t steps = 100, std::string settings = "") {
    const std::string text = settings.empty() ? model : settings;
    return wire::encode(wire::Request{.controller = std::move(controller), .steps = steps, .model_json = text,
                                      .settings_id = digest_hex(text), .genomes = {{id, std::move(genes)}}});
  };
  const std::vector<double> good(60, 0.1);
  std::vector<double> nan_gene = good, big_gene = good;
  nan_gene[7] = 0.0 / 0.0;
  big_gene[9] = 1.5;
  to_worker("\x01\x02 garbage");
  const std::string valid = request(100, good);
  to_worker(valid.substr(0, valid.size() / 2));
  to_worker(kWrongVersion);
  to_worker(std::string(100'000, 'z'));
  int bad = 0;
  to_worker(request(1, std::vector<double>(59, 0.1))), ++bad;          // wrong genome length
  to_worker(request(2, nan_gene)), ++bad;                              // NaN gene
  to_worker(request(3, big_gene)), ++bad;                              // gene out of range
  to_worker(request(4, good, "cpg")), ++bad;                           // unknown controller
  to_worker(request(5, good, "decoupled", 0)), ++bad;                  // zero steps
  to_worker(request(6, good, "decoupled", 100, "{not json")), ++bad;   // malformed settings
  to_worker(request(7, good, "decoupled", 100, R"({"dt": 1})")), ++bad;  // unknown setting
  to_worker(request(8, good, "decoupled", 100, R"({"time_step_s": 5})")), ++bad;  // out of range
  to_worker(wire::encode(wire::Request{.controller = "decoupled", .steps = 100, .settings_id = "feedfacefeedface",
                                       .genomes = {{9, good}}})), ++bad;   // settings never sent
  to_worker(wire::encode(wire::Request{.controller = "decoupled", .steps = 100, .model_json = model,
                                       .settings_id = "0000000000000000", .genomes = {{10, good}}})), ++bad;  // wrong digest
  // A batch of a bad genome and a good one: only the bad one is refused.
  to_worker(wire::encode(wire::Request{.controller = "decoupled", .steps = 100, .model_json = model,
                                       .settings_id = digest_hex(model), .genomes = {{11, nan_gene}, {101, good}}})), ++bad;
  // And a good one that asks for the gait descriptors (101 did not).
  to_worker(wire::encode(wire::Request{.controller = "decoupled", .steps = 100, .model_json = model,
                                       .settings_id = digest_hex(model), .genomes = {{100, good}}, .descriptors = true}));
  int errors = 0, answered_good = 0;
  std::size_t descriptors_asked = 0, descriptors_unasked = 0;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < deadline && (errors < bad || answered_good < 2)) {
    std::vector<zmq::message_t> frames;
    std::vector<zmq::pollitem_t> items{{router.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 100ms);
    while (zmq::recv_multipart(router, std::back_inserter(frames), zmq::recv_flags::dontwait)) {
      if (frames.size() == 2) {
        if (auto d = wire::decode(frames[1].to_string_view()); d.value) {
          std::vector<wire::Result> results;
          if (const auto* r = std::get_if<wire::Result>(&*d.value)) results.push_back(*r);
          if (const auto* b = std::get_if<wire::ResultBatch>(&*d.value)) results = b->results;
          for (const wire::Result& r : results) {
            if (!r.error.empty()) ++errors;
            if ((r.genome_id == 100 || r.genome_id == 101) && r.error.empty() && r.steps > 0) ++answered_good;
            (r.genome_id == 100 ? descriptors_asked : descriptors_unasked) += r.descriptors.size();
          }
        }
      }
      frames.clear();
    }
  }
  std::cout << nlohmann::json{{"bad_requests", bad}, {"error_results", errors}, {"good_answered", answered_good},
                              {"dropped_unparsable", 4}, {"descriptors_asked", descriptors_asked},
                              {"descriptors_unasked", descriptors_unasked}}.dump()
            << "\n";
  const bool descriptors = descriptors_asked == kGaitDescriptorCount && descriptors_unasked == 0;
  return errors == bad && answered_good == 2 && descriptors ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hostile peer for bipedevo's fault tests"};
  std::string master, worker_bind, liar;
  int flood = 20000, seconds = 20;
  app.add_option("--master", master, "attack the master's worker endpoint");
  app.add_option("--worker-bind", worker_bind, "play a master at this endpoint for a worker to connect to");
  app.add_option("--flood", flood, "garbage messages in the flood (default 20000)");
  app.add_option("--lie", liar, "be a worker at this master endpoint that lies about every fitness");
  app.add_option("--seconds", seconds, "with --lie: for this long (default 20)");
  CLI11_PARSE(app, argc, argv);
  if (!master.empty()) return attack_master(master, flood);
  if (!worker_bind.empty()) return attack_worker(worker_bind);
  if (!liar.empty()) return lie(liar, seconds);
  std::cerr << "give --master or --worker-bind\n";
  return 2;
}
