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
