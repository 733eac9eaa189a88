#include "master/lease_book.h"

#include <algorithm>

namespace bipedevo {

void LeaseBook::open(std::span<const EvaluationTask> tasks) {
  tasks_ = tasks;
  results_.assign(tasks.size(), std::nullopt);
  result_by_.assign(tasks.size(), std::string());
  provisional_.assign(tasks.size(), std::nullopt);
  asked_.assign(tasks.size(), {});
  index_of_.clear();
  queue_.clear();
  second_opinions_.clear();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    index_of_[tasks[i].genome_id] = i;
    queue_.push_back(i);
  }
  pending_ = tasks.size();
}

std::optional<std::size_t> LeaseBook::find(std::uint64_t genome_id) const {
  const auto it = index_of_.find(genome_id);
  if (it == index_of_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> LeaseBook::next_for(const std::string& worker) {
  for (auto it = second_opinions_.begin(); it != second_opinions_.end(); ++it) {
    if (provisional_[*it] && provisional_[*it]->by != worker) {
      const std::size_t index = *it;
      second_opinions_.erase(it);
      return index;
    }
  }
  while (!queue_.empty()) {
    const std::size_t index = queue_.front();
    queue_.pop_front();
    if (!results_[index] && !provisional_[index]) return index;  // else final or held meanwhile
  }
  return std::nullopt;
}

void LeaseBook::leased(std::size_t index, const std::string& worker) { asked_[index].push_back(worker); }

bool LeaseBook::was_asked(std::size_t index, const std::string& worker) const {
  return std::find(asked_[index].begin(), asked_[index].end(), worker) != asked_[index].end();
}

bool LeaseBook::requeue(std::size_t index) {
  if (results_[index]) return false;
  (provisional_[index] ? second_opinions_ : queue_).push_front(index);
  return true;
}

void LeaseBook::retry(std::size_t index) { queue_.push_back(index); }

void LeaseBook::hold(std::size_t index, const EvaluationResult& value, const std::string& by) {
  provisional_[index] = Opinion{value, by};
  second_opinions_.push_back(index);
}

LeaseBook::Opinion LeaseBook::take_provisional(std::size_t index) {
  Opinion first = *provisional_[index];
  provisional_[index].reset();
  return first;
}

void LeaseBook::accept(std::size_t index, const EvaluationResult& value, const std::string& by) {
  results_[index] = value;
  result_by_[index] = by;
  --pending_;
  ++done_total_;
}

void LeaseBook::revoke(const std::string& by) {
  for (std::size_t k = 0; k < results_.size(); ++k) {
    if (results_[k] && result_by_[k] == by) {
      results_[k].reset();
      ++pending_;
      --done_total_;
      queue_.push_back(k);
    }
    if (provisional_[k] && provisional_[k]->by == by) {
      provisional_[k].reset();
      queue_.push_back(k);
    }
  }
}

std::vector<EvaluationResult> LeaseBook::results() const {
  std::vector<EvaluationResult> out;
  out.reserve(results_.size());
  for (const auto& result : results_) out.push_back(*result);
  return out;
}

}  // namespace bipedevo
