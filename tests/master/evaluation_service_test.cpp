// The evaluation service over inproc://: a scripted client sends batches, a scripted worker
// answers the dispatcher's requests; replies in the batch's order, the cache, refusals with their
// reason, and a client's cancel.
#include "master/evaluation_service.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <thread>

#include <gtest/gtest.h>
#include <zmq.hpp>

#include "common/sim/genome.h"

namespace bipedevo {
namespace {

using namespace std::chrono_literals;

// A DEALER that sends messages and waits for decoded replies.
class Peer {
 public:
  Peer(zmq::context_t& context, const std::string& endpoint) : socket_(context, zmq::socket_type::dealer) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.connect(endpoint);
  }
  void send(const wire::Message& message) { socket_.send(zmq::buffer(wire::encode(message)), zmq::send_flags::none); }
  std::optional<wire::Message> receive(std::chrono::milliseconds wait) {
    socket_.set(zmq::sockopt::rcvtimeo, static_cast<int>(wait.count()));
    zmq::message_t message;
    if (!socket_.recv(message)) return std::nullopt;
    wire::Decoded decoded = wire::decode(message.to_string_view(), wire::kMaxClientMessageBytes);
    if (!decoded) return std::nullopt;
    return *decoded;
  }

 private:
  zmq::socket_t socket_;
};

class ServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dispatcher_.emplace(context_, DispatcherConfig{.bind = "inproc://workers", .heartbeat_interval_ms = 20,
                                                    .heartbeat_timeout_ms = 2000}, stop_);
    service_.emplace(context_, ServiceConfig{.bind = "inproc://clients", .heartbeat_timeout_ms = 2000}, *dispatcher_, stop_);
    thread_ = std::thread([this] { service_->run(); });
    worker_.emplace(context_, "inproc://workers");
    worker_->send(wire::Hello{.worker_id = "w", .build = "test", .capacity = 8});
    worker_thread_ = std::thread([this] { serve_worker(); });
  }
  void TearDown() override { finish(); }
  // Stops the service and the worker; their counters may be read afterwards.
  void finish() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (worker_thread_.joinable()) worker_thread_.join();
  }
  // The worker: answers each genome with the sum of its genes.
  void serve_worker() {
    while (!stop_) {
      const auto message = worker_->receive(20ms);
      worker_->send(wire::Heartbeat{.worker_id = "w"});
      const auto* request = message ? std::get_if<wire::Request>(&*message) : nullptr;
      if (request == nullptr || hold_) continue;
      wire::ResultBatch batch;
      for (const wire::Genome& genome : request->genomes) {
        double sum = 0;
        for (double g : genome.genes) sum += g;
        batch.results.push_back({.genome_id = genome.genome_id, .fitness = sum, .steps = request->steps,
                                 .stop = "completed", .worker_id = "w"});
        ++evaluated_;
      }
      worker_->send(batch);
    }
  }
  // COUNT genomes of genes scale x (0 .. 49): SCALE at most 1/49 keeps them in [-1, 1].
  static wire::ClientBatch batch(std::uint64_t id, std::uint32_t count, double scale = 0.01) {
    wire::ClientBatch b{.batch_id = id, .controller = "decoupled", .steps = 100, .model_json = "{}", .genome_count = count};
    for (std::uint32_t i = 0; i < count * 60; ++i) b.genes.push_back(round_gene(scale * static_cast<double>(i % 50)));
    return b;
  }
  wire::ClientReply reply_to(Peer& client, const wire::ClientBatch& sent) {
    client.send(sent);
    for (int i = 0; i < 250; ++i) {
      const auto message = client.receive(20ms);
      if (!message) {
        client.send(wire::Heartbeat{});
        continue;
      }
      if (const auto* reply = std::get_if<wire::ClientReply>(&*message)) return *reply;
    }
    ADD_FAILURE() << "no reply to batch " << sent.batch_id;
    return {};
  }

  zmq::context_t context_;
  std::atomic<bool> stop_{false};
  std::atomic<int> evaluated_{0};
  std::atomic<bool> hold_{false};  // the worker takes requests but does not answer them
  std::optional<ZmqDispatcher> dispatcher_;
  std::optional<EvaluationService> service_;
  std::optional<Peer> worker_;
  std::thread thread_, worker_thread_;
};

TEST_F(ServiceTest, ABatchIsAnsweredInItsOrderAndAgainFromTheCache) {
  Peer client(context_, "inproc://clients");
  const wire::ClientBatch sent = batch(7, 3);
  const wire::ClientReply first = reply_to(client, sent);
  ASSERT_EQ(first.error, "");
  ASSERT_EQ(first.fitness.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    double sum = 0;
    for (std::size_t i = 0; i < 60; ++i) sum += sent.genes[k * 60 + i];
    EXPECT_EQ(first.fitness[k], sum);
  }
  const int before = evaluated_;
  wire::ClientBatch again = sent;
  again.batch_id = 8;
  const wire::ClientReply second = reply_to(client, again);
  EXPECT_EQ(second.fitness, first.fitness);
  EXPECT_EQ(second.cache_hits, 3u);
  EXPECT_EQ(evaluated_, before);
}

TEST_F(ServiceTest, ABadBatchIsRefusedWithItsReasonAndTheServiceGoesOn) {
  Peer client(context_, "inproc://clients");
  wire::ClientBatch short_genes = batch(1, 2);
  short_genes.genes.pop_back();
  EXPECT_NE(reply_to(client, short_genes).error.find("genes for 2 genomes"), std::string::npos);
  wire::ClientBatch bad_setting = batch(2, 1);
  bad_setting.model_json = R"({"colour": 3})";
  EXPECT_NE(reply_to(client, bad_setting).error.find("settings refused"), std::string::npos);
  EXPECT_EQ(reply_to(client, batch(3, 1, 0.02)).error, "");
  finish();
  EXPECT_EQ(service_->counters().batches_refused, 2u);
  EXPECT_EQ(service_->counters().batches_served, 1u);
}

TEST_F(ServiceTest, ACancelledBatchIsNeverAnswered) {
  Peer client(context_, "inproc://clients");
  hold_ = true;
  client.send(batch(5, 4, 0.015));
  client.send(wire::ClientCancel{.batch_ids = {5}});
  std::this_thread::sleep_for(100ms);
  hold_ = false;
  EXPECT_EQ(reply_to(client, batch(6, 1, 0.005)).batch_id, 6u);  // no reply for 5 comes before 6's
  finish();
  EXPECT_EQ(service_->counters().batches_cancelled, 1u);
  EXPECT_EQ(service_->counters().batches_served, 1u);
}

}  // namespace
}  // namespace bipedevo
