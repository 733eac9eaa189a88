#include "common/wire_codec.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bipedevo/v1/bipedevo.pb.h"

namespace bipedevo::wire {
namespace {

using ::testing::HasSubstr;

TEST(WireCodec, RoundTripsARequest) {
  Request request{.run_id = "decoupled-seed1", .generation = 3, .genome_id = 77, .controller = "global",
                  .genes = std::vector<double>(72, -0.25), .steps = 2000, .model_json = "{}"};
  const Decoded decoded = decode(encode(request));
  ASSERT_TRUE(decoded.message.has_value()) << decoded.error;
  const auto& back = std::get<Request>(*decoded.message);
  EXPECT_EQ(back.genome_id, 77u);
  EXPECT_EQ(back.genes, request.genes);
  EXPECT_EQ(back.controller, "global");
  EXPECT_EQ(back.steps, 2000u);
}

TEST(WireCodec, RefusesGarbageNamingWhy) {
  EXPECT_THAT(decode("\xff\xff\xff garbage").error, HasSubstr("malformed message"));
  EXPECT_THAT(decode("").error, HasSubstr("wrong protocol version 0"));
  EXPECT_THAT(decode(std::string(kMaxMessageBytes + 1, 'x')).error, HasSubstr("oversized message"));
}

TEST(WireCodec, RefusesAWrongProtocolVersion) {
  bipedevo::v1::Envelope envelope;
  envelope.set_protocol_version(2);
  envelope.mutable_heartbeat()->set_worker_id("w");
  EXPECT_THAT(decode(envelope.SerializeAsString()).error, HasSubstr("wrong protocol version 2, expected 1"));
}

TEST(WireCodec, RefusesAResultWithNaNFitness) {
  const std::string bytes = encode(Result{.genome_id = 5, .fitness = std::nan(""), .steps = 10, .stop = "fell"});
  EXPECT_THAT(decode(bytes).error, HasSubstr("fitness is not finite"));
}

TEST(WireCodec, RefusesAnEmptyEnvelopeAndABadHello) {
  bipedevo::v1::Envelope envelope;
  envelope.set_protocol_version(1);
  EXPECT_THAT(decode(envelope.SerializeAsString()).error, HasSubstr("no body"));
  EXPECT_THAT(decode(encode(Hello{.worker_id = "w", .capacity = 0})).error, HasSubstr("capacity must be in [1, 4096]"));
}

}  // namespace
}  // namespace bipedevo::wire
