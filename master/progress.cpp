#include "master/progress.h"

namespace bipedevo {

std::string to_string(RunPhase phase) {
  switch (phase) {
    case RunPhase::kStarting: return "starting";
    case RunPhase::kWaitingForWorkers: return "waiting_for_workers";
    case RunPhase::kEvaluating: return "evaluating";
    case RunPhase::kFinished: return "finished";
  }
  return "starting";
}

ProgressFigures progress_figures(const ProgressBoard& board, const EvaluatorCounters& counters) {
  ProgressFigures f;
  f.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - board.started).count();
  f.evaluations_done = board.evaluations_before_session + counters.evaluations_done;
  if (f.elapsed_seconds > 0) f.evaluations_per_second = static_cast<double>(counters.evaluations_done) / f.elapsed_seconds;
  if (board.generations_this_session > 0) {
    const double per_generation = f.elapsed_seconds / board.generations_this_session;
    f.remaining_seconds = per_generation * (board.generations - board.generation);
  }
  return f;
}

}  // namespace bipedevo
