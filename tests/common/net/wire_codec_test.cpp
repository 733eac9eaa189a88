#include "common/net/wire_codec.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bipedevo/v2/bipedevo.pb.h"

namespace bipedevo::wire {
namespace {

using ::testing::HasSubstr;

TEST(WireCodec, RoundTripsABatchRequest) {
  Request request{.run_id = "decoupled-seed1", .generation = 3, .controller = "global", .steps = 2000,
                  .model_json = "{}", .settings_id = "abc",
                  .genomes = {{77, std::vector<double>(72, -0.25)}, {78, std::vector<double>(72, 0.5)}}};
  const Decoded decoded = decode(encode(request));
  ASSERT_TRUE(decoded.value.has_value()) << decoded.error;
  const auto& back = std::get<Request>(*decoded.value);
  ASSERT_EQ(back.genomes.size(), 2u);
  EXPECT_EQ(back.genomes[0].genome_id, 77u);
  EXPECT_EQ(back.genomes[1].genes, request.genomes[1].genes);
  EXPECT_EQ(back.controller, "global");
  EXPECT_EQ(back.steps, 2000u);
  EXPECT_EQ(back.settings_id, "abc");
}

TEST(WireCodec, RefusesAnEmptyOrOversizedBatch) {
  EXPECT_THAT(decode(encode(Request{.controller = "global"})).error, HasSubstr("0 genomes, must be 1 to 64"));
  Request big{.controller = "decoupled"};
  big.genomes.assign(kMaxBatch + 1, Genome{1, {0.5}});
  EXPECT_THAT(decode(encode(big)).error, HasSubstr("65 genomes"));
  ResultBatch results;
  results.results.assign(kMaxBatch + 1, Result{.genome_id = 1, .steps = 1, .stop = "fell"});
  EXPECT_THAT(decode(encode(results)).error, HasSubstr("65 results"));
  EXPECT_THAT(decode(encode(ResultBatch{})).error, HasSubstr("0 results"));
}

TEST(WireCodec, RoundTripsAResultBatchAndRefusesOneBadResultInIt) {
  ResultBatch batch{{Result{.genome_id = 1, .fitness = 2.5, .steps = 9, .stop = "fell"},
                     Result{.genome_id = 2, .error = "bad request: x"}}};
  const Decoded decoded = decode(encode(batch));
  ASSERT_TRUE(decoded.value.has_value()) << decoded.error;
  const auto& back = std::get<ResultBatch>(*decoded.value);
  ASSERT_EQ(back.results.size(), 2u);
  EXPECT_EQ(back.results[0].fitness, 2.5);
  EXPECT_EQ(back.results[1].error, "bad request: x");
  batch.results[1] = Result{.genome_id = 3, .fitness = std::nan(""), .steps = 1, .stop = "fell"};
  EXPECT_THAT(decode(encode(batch)).error, HasSubstr("result batch: result for genome 3: fitness is not finite"));
}

TEST(WireCodec, GaitDescriptorsTravelWithTheRequestAndTheResultNaNIncluded) {
  Request request{.controller = "decoupled", .genomes = {{1, {0.5}}}, .descriptors = true};
  const Decoded asked = decode(encode(request));
  ASSERT_TRUE(asked.value.has_value()) << asked.error;
  EXPECT_TRUE(std::get<Request>(*asked.value).descriptors);
  request.descriptors = false;
  EXPECT_FALSE(std::get<Request>(*decode(encode(request)).value).descriptors);

  Result result{.genome_id = 4, .fitness = 1.5, .steps = 9, .stop = "fell", .descriptors = {180.0, std::nan(""), -0.3}};
  const Decoded back = decode(encode(ResultBatch{{result}}));
  ASSERT_TRUE(back.value.has_value()) << back.error;
  const std::vector<double>& d = std::get<ResultBatch>(*back.value).results.at(0).descriptors;
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], 180.0);
  EXPECT_TRUE(std::isnan(d[1]));
  result.descriptors[2] = INFINITY;
  EXPECT_THAT(decode(encode(result)).error, HasSubstr("result for genome 4: a descriptor is infinite"));
  result.descriptors.assign(kMaxDescriptors + 1, 0.0);
  EXPECT_THAT(decode(encode(result)).error, HasSubstr("65 descriptors, at most 64"));
}

TEST(WireCodec, AClientAsksForGaitDescriptorsAndTheReplyHoldsThemGenomeAfterGenome) {
  const Decoded batch = decode(encode(ClientBatch{.batch_id = 1, .controller = "decoupled", .steps = 10,
                                                  .genome_count = 1, .genes = {0.5}, .descriptors = true}));
  ASSERT_TRUE(batch.value.has_value()) << batch.error;
  EXPECT_TRUE(std::get<ClientBatch>(*batch.value).descriptors);
  ClientReply reply{.batch_id = 1, .fitness = {1, 2}, .steps = {5, 5}, .stop = {"fell", "fell"},
                    .descriptors = std::vector<double>(14, 0.25)};
  const Decoded back = decode(encode(reply));
  ASSERT_TRUE(back.value.has_value()) << back.error;
  EXPECT_EQ(std::get<ClientReply>(*back.value).descriptors, reply.descriptors);
  reply.descriptors.pop_back();
  EXPECT_THAT(decode(encode(reply)).error, HasSubstr("client reply: 13 descriptors for 2 genomes"));
}

TEST(WireCodec, RefusesGarbageNamingWhy) {
  EXPECT_THAT(decode("\xff\xff\xff garbage").error, HasSubstr("malformed message"));
  EXPECT_THAT(decode("").error, HasSubstr("wrong protocol version 0"));
  EXPECT_THAT(decode(std::string(kMaxMessageBytes + 1, 'x')).error, HasSubstr("oversized message"));
}

TEST(WireCodec, RefusesAWrongProtocolVersion) {
  bipedevo::v2::Envelope envelope;
  envelope.set_protocol_version(1);
  envelope.mutable_heartbeat()->set_worker_id("w");
  EXPECT_THAT(decode(envelope.SerializeAsString()).error, HasSubstr("wrong protocol version 1, expected 2"));
}

TEST(WireCodec, RefusesAResultWithNaNFitness) {
  const std::string bytes = encode(Result{.genome_id = 5, .fitness = std::nan(""), .steps = 10, .stop = "fell"});
  EXPECT_THAT(decode(bytes).error, HasSubstr("fitness is not finite"));
}

TEST(WireCodec, RefusesAnEmptyEnvelopeAndABadHello) {
  bipedevo::v2::Envelope envelope;
  envelope.set_protocol_version(kProtocolVersion);
  EXPECT_THAT(decode(envelope.SerializeAsString()).error, HasSubstr("no body"));
  EXPECT_THAT(decode(encode(Hello{.worker_id = "w", .capacity = 0})).error, HasSubstr("capacity must be in [1, 4096]"));
}

}  // namespace
}  // namespace bipedevo::wire

namespace bipedevo::wire {
namespace {

TEST(WireCodec, RoundTripsTheDashboardsQuestionsAndAnswers) {
  const ProgressRequest request{.include_history = true, .history_from = 12, .include_workers = true,
                                .include_generation_best = true, .generation_best = 7};
  const Decoded a = decode(encode(request));
  ASSERT_TRUE(a.value) << a.error;
  const auto& r = std::get<ProgressRequest>(*a.value);
  EXPECT_TRUE(r.include_history && r.include_workers && r.include_generation_best);
  EXPECT_EQ(r.history_from, 12u);
  EXPECT_EQ(r.generation_best, 7u);

  ProgressReply reply{.run_id = "r", .generation = 3};
  reply.history.push_back({.generation = 2, .best = 1.5, .mean = 1, .median = 1.25, .worst = 0, .evaluations = 9,
                           .cache_hits = 1, .stops = {4, 5, 0, 1, 0}, .diversity = 0.25, .distinct = 8});
  reply.workers.push_back({.worker_id = "host:1", .threads = 2, .capacity = 4, .evaluations_done = 10,
                           .evaluations_per_second = 3.5, .in_flight = 2, .seconds_since_heard = 0.1});
  reply.stop_reasons = {"completed", "fell"};
  reply.generation_best_json = "{\"genes\": []}";
  const Decoded b = decode(encode(reply));
  ASSERT_TRUE(b.value) << b.error;
  const auto& p = std::get<ProgressReply>(*b.value);
  ASSERT_EQ(p.history.size(), 1u);
  EXPECT_EQ(p.history[0].stops, (std::vector<std::uint32_t>{4, 5, 0, 1, 0}));
  EXPECT_EQ(p.history[0].diversity, 0.25);
  ASSERT_EQ(p.workers.size(), 1u);
  EXPECT_EQ(p.workers[0].worker_id, "host:1");
  EXPECT_EQ(p.workers[0].in_flight, 2u);
  EXPECT_EQ(p.stop_reasons, reply.stop_reasons);
  EXPECT_EQ(p.generation_best_json, reply.generation_best_json);
}

TEST(WireCodec, RoundTripsTheEvaluationServiceMessages) {
  const ClientBatch batch{.batch_id = 9, .controller = "decoupled", .steps = 1500, .model_json = R"({"friction_mu":0.5})",
                          .genome_count = 2, .genes = std::vector<double>(120, 0.25)};
  const Decoded a = decode(encode(batch), kMaxClientMessageBytes);
  ASSERT_TRUE(a.value.has_value()) << a.error;
  const auto& b = std::get<ClientBatch>(*a.value);
  EXPECT_EQ(b.batch_id, 9u);
  EXPECT_EQ(b.genome_count, 2u);
  EXPECT_EQ(b.genes, batch.genes);
  EXPECT_EQ(b.model_json, batch.model_json);
  const ClientReply reply{.batch_id = 9, .fitness = {1.5, -0.25}, .steps = {2000, 17}, .stop = {"completed", "fell"},
                          .cache_hits = 1};
  const Decoded r = decode(encode(reply), kMaxClientMessageBytes);
  ASSERT_TRUE(r.value.has_value()) << r.error;
  EXPECT_EQ(std::get<ClientReply>(*r.value).fitness, reply.fitness);
  EXPECT_EQ(std::get<ClientReply>(*r.value).stop, reply.stop);
  const Decoded c = decode(encode(ClientCancel{{3, 4}}));
  ASSERT_TRUE(c.value.has_value()) << c.error;
  EXPECT_EQ(std::get<ClientCancel>(*c.value).batch_ids, (std::vector<std::uint64_t>{3, 4}));
}

TEST(WireCodec, AClientBatchOverTheWorkerLimitNeedsTheClientLimit) {
  const ClientBatch batch{.batch_id = 1, .controller = "decoupled", .steps = 100, .genome_count = 200,
                          .genes = std::vector<double>(200 * 60, 0.5)};
  const std::string bytes = encode(batch);
  EXPECT_THAT(decode(bytes).error, HasSubstr("oversized message"));
  EXPECT_TRUE(decode(bytes, kMaxClientMessageBytes).value.has_value());
  ClientReply uneven{.batch_id = 1, .fitness = {1.0}, .steps = {}, .stop = {"fell"}};
  EXPECT_THAT(decode(encode(uneven)).error, HasSubstr("differ in length"));
}

TEST(WireCodec, AFullHistoryReplyStaysUnderTheMessageLimit) {
  ProgressReply reply;
  for (std::uint32_t g = 0; g < kMaxHistoryRows; ++g) {
    reply.history.push_back({.generation = g, .best = 1e300, .mean = -1e300, .median = 0.1, .worst = 0.2,
                             .evaluations = 4'000'000'000u, .cache_hits = 4'000'000'000u,
                             .stops = {4'000'000'000u, 4'000'000'000u, 4'000'000'000u, 4'000'000'000u, 4'000'000'000u},
                             .diversity = 0.3, .distinct = 4'000'000'000u});
  }
  for (std::size_t w = 0; w < kMaxWorkerRows; ++w) {
    reply.workers.push_back({.worker_id = std::string(64, 'w'), .evaluations_done = ~0ull});
  }
  EXPECT_LT(encode(reply).size(), kMaxMessageBytes);
}

}  // namespace
}  // namespace bipedevo::wire
