// The status server: it answers while the run evaluates (its own thread), with the history,
// and the population's diversity it reports.
#include "master/status_server.h"

#include <future>

#include <gtest/gtest.h>

#include "master/ga.h"
#include "master/local_evaluator.h"

namespace bipedevo {
namespace {

std::optional<wire::ProgressReply> ask(zmq::context_t& context, const std::string& endpoint,
                                       const wire::ProgressRequest& request) {
  zmq::socket_t socket(context, zmq::socket_type::req);
  socket.set(zmq::sockopt::linger, 0);
  socket.connect(endpoint);
  socket.send(zmq::buffer(wire::encode(request)), zmq::send_flags::none);
  std::vector<zmq::pollitem_t> items{{socket.handle(), 0, ZMQ_POLLIN, 0}};
  zmq::poll(items, std::chrono::milliseconds(2000));
  zmq::message_t message;
  if (!(items[0].revents & ZMQ_POLLIN) || !socket.recv(message, zmq::recv_flags::dontwait)) return std::nullopt;
  const wire::Decoded decoded = wire::decode(message.to_string_view());
  const auto* reply = decoded.value ? std::get_if<wire::ProgressReply>(&*decoded.value) : nullptr;
  if (reply == nullptr) return std::nullopt;
  return *reply;
}

TEST(StatusServer, AnswersWhileTheEvaluatorIsBusyOnTheRunsThread) {
  const EvaluationSettings settings{.controller = Controller::kDecoupled, .steps = 2000, .model = ModelConfig{}};
  Random random(8);
  std::uint64_t next_id = 0;
  const auto population = random_population(60, 60, random, next_id);
  std::vector<EvaluationTask> tasks;
  for (const auto& individual : population) tasks.push_back({.genome_id = individual.id, .genes = individual.genes});
  LocalEvaluator evaluator(1);
  ProgressBoard board;
  board.run_id = "test-run";
  board.state = RunPhase::kEvaluating;
  zmq::context_t context;
  StatusServer server(context, "tcp://127.0.0.1:*", board, evaluator);
  auto running = std::async(std::launch::async, [&] { return evaluator.evaluate(tasks, settings); });
  int answered_during = 0;
  while (running.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready) {
    const auto reply = ask(context, server.endpoint(), {});
    ASSERT_TRUE(reply.has_value()) << "no answer while the evaluator ran";
    EXPECT_EQ(reply->run_id, "test-run");
    if (running.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready) ++answered_during;
  }
  EXPECT_GE(answered_during, 1);
  EXPECT_EQ(running.get().size(), tasks.size());
}

TEST(StatusServer, IslandsBestsTravelInPagesThatFitAMessage) {
  LocalEvaluator evaluator(1);
  ProgressBoard board;
  for (int g = 0; g < 3; ++g) {
    GenerationRow row{.island_best = std::vector<double>(1000, 0.25 * g), .migration = g == 2};
    row.stats.generation = g;
    board.history.push_back(row);
  }
  // 1,000 islands: two rows fit the page (2,000 values), the third waits for the next request.
  const wire::ProgressReply first = progress_reply(board, evaluator, {.include_history = true});
  ASSERT_EQ(first.history.size(), 2u);
  EXPECT_LT(wire::encode(first).size(), wire::kMaxMessageBytes);
  const auto decoded = wire::decode(wire::encode(first));
  const auto& back = std::get<wire::ProgressReply>(*decoded.value);
  ASSERT_EQ(back.history[1].island_best.size(), 1000u);
  EXPECT_EQ(back.history[1].island_best[999], 0.25);
  const wire::ProgressReply rest = progress_reply(board, evaluator, {.include_history = true, .history_from = 2});
  ASSERT_EQ(rest.history.size(), 1u);
  EXPECT_TRUE(rest.history[0].migration);
  EXPECT_FALSE(first.history[0].migration);
}

TEST(StatusServer, HistoryFromAGenerationOnWithStopReasonsAndDiversity) {
  LocalEvaluator evaluator(1);
  ProgressBoard board;
  for (int g = 0; g < 5; ++g) {
    GenerationRow row;
    row.stats.generation = g;
    row.stats.best = g * 1.5;
    row.stats.stops[1] = 7;
    row.diversity = 0.5 - 0.1 * g;
    row.distinct = 10 - g;
    board.history.push_back(row);
  }
  const wire::ProgressReply reply = progress_reply(board, evaluator, {.include_history = true, .history_from = 3});
  ASSERT_EQ(reply.history.size(), 2u);
  EXPECT_EQ(reply.history[0].generation, 3u);
  EXPECT_EQ(reply.history[1].best, 6.0);
  EXPECT_EQ(reply.history[0].stops.at(1), 7u);
  EXPECT_DOUBLE_EQ(reply.history[0].diversity, 0.2);
  EXPECT_EQ(reply.history[1].distinct, 6u);
  ASSERT_EQ(reply.stop_reasons.size(), static_cast<std::size_t>(kStopReasonCount));
  EXPECT_EQ(reply.stop_reasons[1], "fell");
  // A run without the cut-off names only the reasons its walks can end by.
  board.stop_reasons = static_cast<int>(StopReason::kHopeless);
  const auto reasons = progress_reply(board, evaluator, {.include_history = true}).stop_reasons;
  ASSERT_EQ(reasons.size(), static_cast<std::size_t>(StopReason::kHopeless));
  EXPECT_EQ(reasons.back(), "unstable");
  EXPECT_TRUE(progress_reply(board, evaluator, {.include_history = true, .history_from = 9}).history.empty());
  EXPECT_TRUE(progress_reply(board, evaluator, {}).history.empty());
  // A generation not done has no genome file to give.
  EXPECT_EQ(progress_reply(board, evaluator, {.include_generation_best = true, .generation_best = 5}).generation_best_json, "");
}

TEST(PopulationDiversity, RmsGeneDistanceOverPairsAndDistinctGenomes) {
  std::vector<Individual> population(3);
  population[0].genes = {0, 0};
  population[1].genes = {0, 0};
  population[2].genes = {1, 1};
  const Diversity d = population_diversity(population);
  EXPECT_EQ(d.distinct, 2);
  // pairs: (0,1) 0, (0,2) 1, (1,2) 1 -> mean 2/3
  EXPECT_DOUBLE_EQ(d.mean_distance, 2.0 / 3.0);
  EXPECT_EQ(population_diversity({}).distinct, 0);
}

}  // namespace
}  // namespace bipedevo
