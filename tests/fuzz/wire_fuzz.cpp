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
  if (!decoded.value) return 0;
  // What decodes re-encodes to bytes that decode to the same kind of message.
  const wire::Decoded again = wire::decode(wire::encode(*decoded.value));
  if (!again.value || again.value->index() != decoded.value->index()) std::abort();
  if (const auto* request = std::get_if<wire::Request>(&*decoded.value)) {
    // Every genome is either a task or refused with a reason, never both, never neither.
    RequestValidator validator;
    const ValidatedRequest validated = validator.validate(*request, "fuzz");
    if (validated.tasks.size() + validated.refused.size() != request->genomes.size()) std::abort();
    for (const wire::Result& refused : validated.refused) {
      if (refused.error.empty()) std::abort();
    }
  }
  // A result is either accepted or refused with a reason.
  auto check = [](const wire::Result& result) {
    const Checked<EvaluationResult> checked = validate_result(result, 2000);
    if (checked.value.has_value() == !checked.error.empty()) std::abort();
  };
  if (const auto* result = std::get_if<wire::Result>(&*decoded.value)) check(*result);
  if (const auto* batch = std::get_if<wire::ResultBatch>(&*decoded.value)) {
    for (const wire::Result& result : batch->results) check(result);
  }
  return 0;
}
