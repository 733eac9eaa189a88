// libFuzzer target: arbitrary bytes through the master's and the worker's message handling
// (decode, then the checks each side applies before acting). Must never crash, leak or hang.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/net/wire_codec.h"
#include "master/result_validation.h"
#include "worker/request_validation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bipedevo;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const wire::Decoded decoded = wire::decode(bytes);
  if (!decoded.message) return 0;
  // What decodes re-encodes to bytes that decode to the same kind of message.
  const wire::Decoded again = wire::decode(wire::encode(*decoded.message));
  if (!again.message || again.message->index() != decoded.message->index()) std::abort();
  if (const auto* request = std::get_if<wire::Request>(&*decoded.message)) {
    // Every genome is either a task or refused with a reason, never both, never neither.
    RequestValidator validator;
    const ValidatedRequest validated = validator.validate(*request, "fuzz");
    if (validated.tasks.size() + validated.refused.size() != request->genomes.size()) std::abort();
    for (const wire::Result& refused : validated.refused) {
      if (refused.error.empty()) std::abort();
    }
  }
  if (const auto* result = std::get_if<wire::Result>(&*decoded.message)) {
    std::string why;
    (void)validate_result(*result, 2000, why);
  }
  if (const auto* batch = std::get_if<wire::ResultBatch>(&*decoded.message)) {
    for (const wire::Result& result : batch->results) {
      std::string why;
      (void)validate_result(result, 2000, why);
    }
  }
  return 0;
}
