// What a batch of evaluations has reached: which genomes are queued, leased to which workers,
// held for a second opinion, or done. No sockets: the dispatcher asks it what to send next and
// tells it what came back.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/sim/evaluation.h"
#include "master/evaluator.h"

namespace bipedevo {

class LeaseBook {
 public:
  // A first result held until a different worker confirms it (verification).
  struct Opinion {
    EvaluationResult value;
    std::string by;
  };

  // Starts the book of one job: every task queued, in order.
  void open(std::span<const EvaluationTask> tasks);

  [[nodiscard]] const EvaluationTask& task(std::size_t index) const { return tasks_[index]; }
  [[nodiscard]] std::size_t size() const { return tasks_.size(); }
  // The task's index, if `genome_id` belongs to the batch.
  [[nodiscard]] std::optional<std::size_t> find(std::uint64_t genome_id) const;
  [[nodiscard]] bool finished(std::size_t index) const { return results_[index].has_value(); }
  [[nodiscard]] const std::optional<Opinion>& provisional(std::size_t index) const { return provisional_[index]; }

  // Genomes not yet final.
  [[nodiscard]] std::size_t pending() const { return pending_; }
  // Genomes waiting to be sent: first evaluations and second opinions.
  [[nodiscard]] std::size_t queued() const { return queue_.size() + second_opinions_.size(); }
  [[nodiscard]] std::uint64_t done_total() const { return done_total_; }

  // The next genome `worker` may take: a second opinion it did not give the first of, else the
  // front of the queue. Nothing when there is none for it.
  std::optional<std::size_t> next_for(const std::string& worker);
  // Records that `worker` was sent the genome (its result is then expected from it).
  void leased(std::size_t index, const std::string& worker);
  [[nodiscard]] bool was_asked(std::size_t index, const std::string& worker) const;

  // An unfinished lease goes back to the front of its queue (second opinions to theirs).
  // Returns false when the genome is final already (nothing to re-send).
  bool requeue(std::size_t index);
  // A refused result: the genome goes to the back of the queue, to be tried again.
  void retry(std::size_t index);

  // Holds a first result until another worker's second opinion arrives.
  void hold(std::size_t index, const EvaluationResult& value, const std::string& by);
  // Takes the held first opinion out, to compare with a second.
  Opinion take_provisional(std::size_t index);
  // The final result of a genome.
  void accept(std::size_t index, const EvaluationResult& value, const std::string& by);
  // Undoes every result and first opinion `by` gave in this batch: their genomes are queued again.
  void revoke(const std::string& by);

  // The batch's results in task order (all must be final).
  [[nodiscard]] std::vector<EvaluationResult> results() const;

 private:
  std::span<const EvaluationTask> tasks_;
  std::vector<std::optional<EvaluationResult>> results_;
  std::vector<std::string> result_by_;  // who produced each final result (to revoke a liar's)
  std::vector<std::optional<Opinion>> provisional_;
  std::vector<std::vector<std::string>> asked_;  // index -> workers sent it
  std::unordered_map<std::uint64_t, std::size_t> index_of_;
  std::deque<std::size_t> queue_;
  std::deque<std::size_t> second_opinions_;
  std::size_t pending_ = 0;
  std::uint64_t done_total_ = 0;  // results accepted, less those revoked
};

}  // namespace bipedevo
