// The dispatcher over inproc:// with scripted DEALER peers in the test's own thread: leases within
// a worker's credit, results by genome id, re-dispatch of a silent worker's leases, cancel, owners
// taking turns, and a lying peer caught by a second opinion and the master's referee.
#include "master/zmq_dispatcher.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zmq.hpp>

#include "common/sim/evaluation.h"
#include "common/sim/genome.h"
#include "tests/expected_errors.h"

namespace bipedevo {
namespace {

using namespace std::chrono_literals;

// A worker the test scripts: says hello, collects the genomes it is sent, answers when told.
class ScriptedPeer {
 public:
  ScriptedPeer(zmq::context_t& context, const std::string& endpoint, std::string id, std::uint32_t capacity)
      : socket_(context, zmq::socket_type::dealer), id_(std::move(id)) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.connect(endpoint);
    send(wire::Hello{.worker_id = id_, .build = "test", .capacity = capacity});
  }
  void send(const wire::Message& message) { socket_.send(zmq::buffer(wire::encode(message)), zmq::send_flags::none); }
  // Reads every request waiting; returns how many genomes arrived.
  std::size_t receive() {
    std::size_t count = 0;
    zmq::message_t message;
    while (socket_.recv(message, zmq::recv_flags::dontwait)) {
      const wire::Decoded decoded = wire::decode(message.to_string_view());
      if (!decoded) continue;
      if (const auto* request = std::get_if<wire::Request>(&*decoded)) {
        for (const wire::Genome& genome : request->genomes) held.push_back(genome);
        count += request->genomes.size();
        steps = request->steps;
      }
    }
    return count;
  }
  // Answers every genome held with result(genome).
  void answer_results(const std::function<EvaluationResult(const wire::Genome&)>& result) {
    wire::ResultBatch batch;
    for (const wire::Genome& genome : held) {
      const EvaluationResult r = result(genome);
      batch.results.push_back(wire::Result{.genome_id = genome.genome_id, .fitness = r.fitness,
                                           .steps = static_cast<std::uint32_t>(r.steps), .stop = to_string(r.stop),
                                           .worker_id = id_});
    }
    held.clear();
    if (!batch.results.empty()) send(batch);
  }
  // Answers every genome held with fitness(genome), having walked all the steps asked.
  void answer(const std::function<double(const wire::Genome&)>& fitness) {
    answer_results([&](const wire::Genome& g) {
      return EvaluationResult{.fitness = fitness(g), .steps = static_cast<int>(steps)};
    });
  }
  void heartbeat() { send(wire::Heartbeat{.worker_id = id_}); }

  std::vector<wire::Genome> held;
  std::uint32_t steps = 0;

 private:
  zmq::socket_t socket_;
  std::string id_;
};

struct Tasks {
  explicit Tasks(std::size_t n, std::uint64_t first_id = 1, std::size_t genes_each = 60) : genes(n * genes_each) {
    for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = round_gene(std::sin(static_cast<double>(i) * 0.7));
    for (std::size_t i = 0; i < n; ++i) {
      tasks.push_back({.genome_id = first_id + i, .genes = std::span<const double>(genes).subspan(i * genes_each, genes_each)});
    }
  }
  std::vector<double> genes;
  std::vector<EvaluationTask> tasks;
};

double by_id(const wire::Genome& genome) { return 0.5 * static_cast<double>(genome.genome_id); }

class DispatcherTest : public ::testing::Test {
 protected:
  DispatcherConfig config(const std::string& name) {
    return {.bind = "inproc://" + name, .run_id = "test", .heartbeat_interval_ms = 20, .heartbeat_timeout_ms = 300};
  }
  // Steps the dispatcher (and calls `peers`) until `done` or 5 s.
  static void run_until(ZmqDispatcher& dispatcher, const std::function<bool()>& done,
                        const std::function<void()>& peers = [] {}) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (!done() && std::chrono::steady_clock::now() < deadline) {
      dispatcher.step();
      peers();
    }
    ASSERT_TRUE(done()) << "timed out";
  }
  zmq::context_t context;
  std::atomic<bool> stop{false};
  EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 50, .model = ModelConfig{}};
};

TEST_F(DispatcherTest, LeasesStayWithinAWorkersCreditAndResultsLandByGenomeId) {
  ZmqDispatcher dispatcher(context, config("credit"), stop);
  ScriptedPeer peer(context, dispatcher.endpoint(), "w1", 2);
  Tasks batch(7);
  const auto job = dispatcher.submit(batch.tasks, settings);
  std::size_t most_held = 0;
  run_until(dispatcher, [&] { return dispatcher.finished(job); }, [&] {
    peer.receive();
    most_held = std::max(most_held, peer.held.size());
    std::reverse(peer.held.begin(), peer.held.end());  // answers out of order
    peer.answer(by_id);
  });
  EXPECT_LE(most_held, 2u);
  const std::vector<EvaluationResult> results = dispatcher.take(job);
  ASSERT_EQ(results.size(), 7u);
  for (std::size_t i = 0; i < results.size(); ++i) EXPECT_EQ(results[i].fitness, 0.5 * static_cast<double>(i + 1));
}

TEST_F(DispatcherTest, ASilentWorkersLeasesGoToAnotherAndNoGenomeIsLost) {
  ZmqDispatcher dispatcher(context, config("silent"), stop);
  ScriptedPeer quiet(context, dispatcher.endpoint(), "quiet", 4);
  Tasks batch(4);
  const auto job = dispatcher.submit(batch.tasks, settings);
  run_until(dispatcher, [&] { return quiet.held.size() == 4; }, [&] { quiet.receive(); });
  ScriptedPeer late(context, dispatcher.endpoint(), "late", 4);
  run_until(dispatcher, [&] { return dispatcher.finished(job); }, [&] {
    late.receive();
    late.heartbeat();
    late.answer(by_id);
  });
  EXPECT_EQ(dispatcher.incidents().workers_lost, 1u);
  EXPECT_EQ(dispatcher.incidents().redispatched, 4u);
  quiet.answer(by_id);  // too late: ignored and counted
  run_until(dispatcher, [&] { return dispatcher.incidents().late_results + dispatcher.incidents().unknown_workers > 0; });
  EXPECT_EQ(dispatcher.take(job).size(), 4u);
}

TEST_F(DispatcherTest, ACancelledJobsGenomesAreNeverSentAndItsLateResultsAreIgnored) {
  ZmqDispatcher dispatcher(context, config("cancel"), stop);
  ScriptedPeer peer(context, dispatcher.endpoint(), "w1", 1);
  Tasks first(3, 1), second(2, 100);
  const auto dropped = dispatcher.submit(first.tasks, settings, "a");
  run_until(dispatcher, [&] { return peer.held.size() == 1; }, [&] { peer.receive(); });
  dispatcher.cancel(dropped);
  const auto kept = dispatcher.submit(second.tasks, settings, "b");
  std::vector<std::uint64_t> sent;
  run_until(dispatcher, [&] { return dispatcher.finished(kept); }, [&] {
    peer.receive();
    for (const wire::Genome& g : peer.held) sent.push_back(g.genome_id);
    peer.answer(by_id);
  });
  EXPECT_EQ(std::count_if(sent.begin(), sent.end(), [](std::uint64_t id) { return id < 100; }), 1);  // the one in flight
  EXPECT_EQ(dispatcher.incidents().late_results, 1u);
  EXPECT_EQ(dispatcher.take(kept)[1].fitness, 50.5);
}

TEST_F(DispatcherTest, OwnersTakeTurnsForAWorker) {
  ZmqDispatcher dispatcher(context, config("turns"), stop);
  ScriptedPeer peer(context, dispatcher.endpoint(), "w1", 1);
  Tasks big(6, 1), small(2, 100);
  const auto a = dispatcher.submit(big.tasks, settings, "a");
  const auto b = dispatcher.submit(small.tasks, settings, "b");
  std::vector<std::uint64_t> sent;
  run_until(dispatcher, [&] { return dispatcher.finished(a) && dispatcher.finished(b); }, [&] {
    peer.receive();
    for (const wire::Genome& g : peer.held) sent.push_back(g.genome_id);
    peer.answer(by_id);
  });
  // b's small job is not kept waiting behind a's: its two genomes go out among a's first three.
  ASSERT_GE(sent.size(), 5u);
  EXPECT_EQ(std::count_if(sent.begin(), sent.begin() + 5, [](std::uint64_t id) { return id >= 100; }), 2);
}

TEST_F(DispatcherTest, ALyingWorkerIsCaughtByASecondOpinionAndExcluded) {
  DispatcherConfig checked = config("liar");
  checked.verify_fraction = 1;
  ZmqDispatcher dispatcher(context, checked, stop);
  ScriptedPeer liar(context, dispatcher.endpoint(), "liar", 4);
  // Two honest workers: once the liar is gone, every result still gets its second opinion.
  ScriptedPeer honest(context, dispatcher.endpoint(), "honest", 4);
  ScriptedPeer other(context, dispatcher.endpoint(), "other", 4);
  Tasks batch(2);
  const auto truth = [&](const wire::Genome& g) { return evaluate_genome(g.genes, settings); };
  const auto lie = [&](const wire::Genome& g) {
    EvaluationResult r = truth(g);
    r.fitness += 1.0;
    return r;
  };
  testing_support::expect_error_logs(1);  // the liar's exclusion
  const auto job = dispatcher.submit(batch.tasks, settings);
  run_until(dispatcher, [&] { return dispatcher.finished(job); }, [&] {
    liar.receive();
    liar.answer_results(lie);
    for (ScriptedPeer* peer : {&honest, &other}) {
      peer->receive();
      peer->heartbeat();
      peer->answer_results(truth);
    }
  });
  EXPECT_EQ(dispatcher.incidents().liars_excluded, 1u);
  const std::vector<EvaluationResult> results = dispatcher.take(job);
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].fitness, evaluate_genome(batch.tasks[i].genes, settings).fitness);
  }
}

}  // namespace
}  // namespace bipedevo
