#include "master/lease_book.h"

#include <gtest/gtest.h>

namespace bipedevo {
namespace {

// Three tasks with ids 10, 11, 12 (genes unused by the book).
struct Batch {
  std::vector<double> genes{0.5};
  std::vector<EvaluationTask> tasks{{.genome_id = 10, .genes = genes}, {.genome_id = 11, .genes = genes},
                                    {.genome_id = 12, .genes = genes}};
};

EvaluationResult fitness(double value) { return EvaluationResult{.fitness = value, .steps = 5}; }

TEST(LeaseBook, HandsOutTasksInOrderAndCollectsResultsInTaskOrder) {
  Batch b;
  LeaseBook book;
  book.open(b.tasks);
  EXPECT_EQ(book.pending(), 3u);
  EXPECT_EQ(book.find(11), 1u);
  EXPECT_FALSE(book.find(99));
  std::vector<std::size_t> order;
  while (auto index = book.next_for("w")) order.push_back(*index);
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2}));
  book.accept(2, fitness(3), "w");
  book.accept(0, fitness(1), "w");
  book.accept(1, fitness(2), "w");
  EXPECT_EQ(book.pending(), 0u);
  const auto results = book.results();
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].fitness, 1);
  EXPECT_EQ(results[2].fitness, 3);
  EXPECT_EQ(book.done_total(), 3u);
}

TEST(LeaseBook, RequeuesALostLeaseAtTheFrontAndNeverAFinishedOne) {
  Batch b;
  LeaseBook book;
  book.open(b.tasks);
  const std::size_t first = *book.next_for("w");
  book.accept(first, fitness(1), "w");
  const std::size_t second = *book.next_for("w");
  EXPECT_FALSE(book.requeue(first));  // final already
  EXPECT_TRUE(book.requeue(second));
  EXPECT_EQ(book.next_for("v"), second);  // before the task never sent
  EXPECT_EQ(book.next_for("v"), 2u);
  EXPECT_FALSE(book.next_for("v"));
}

TEST(LeaseBook, ARefusedResultIsRetriedAfterTheRestOfTheQueue) {
  Batch b;
  LeaseBook book;
  book.open(b.tasks);
  const std::size_t first = *book.next_for("w");
  book.retry(first);
  EXPECT_EQ(book.next_for("w"), 1u);
  EXPECT_EQ(book.next_for("w"), 2u);
  EXPECT_EQ(book.next_for("w"), first);
}

TEST(LeaseBook, ASecondOpinionGoesToAnotherWorkerFirstAndALostOneToTheSecondOpinionQueue) {
  Batch b;
  LeaseBook book;
  book.open(b.tasks);
  const std::size_t held = *book.next_for("a");
  book.hold(held, fitness(1), "a");
  EXPECT_EQ(book.pending(), 3u);  // held is not final
  EXPECT_EQ(book.next_for("a"), 1u);      // "a" may not confirm itself: the queue instead
  EXPECT_EQ(book.next_for("b"), held);    // another worker gets the second opinion first
  EXPECT_TRUE(book.requeue(held));        // "b" was lost: back to the second-opinion queue
  EXPECT_EQ(book.queued(), 2u);
  EXPECT_EQ(book.next_for("c"), held);
  const LeaseBook::Opinion first = book.take_provisional(held);
  EXPECT_EQ(first.by, "a");
  EXPECT_FALSE(book.provisional(held));
}

TEST(LeaseBook, RevokingAWorkerQueuesEverythingItGaveAgain) {
  Batch b;
  LeaseBook book;
  book.open(b.tasks);
  while (book.next_for("liar")) {
  }
  book.accept(0, fitness(1), "liar");
  book.hold(1, fitness(2), "liar");
  book.accept(2, fitness(3), "honest");
  EXPECT_EQ(book.pending(), 1u);
  EXPECT_EQ(book.next_for("honest"), 1u);  // the second opinion the liar's first one waits for
  EXPECT_TRUE(book.requeue(1));
  book.revoke("liar");
  EXPECT_EQ(book.pending(), 2u);
  EXPECT_EQ(book.done_total(), 1u);
  EXPECT_FALSE(book.finished(0));
  EXPECT_FALSE(book.provisional(1));
  EXPECT_TRUE(book.finished(2));
  EXPECT_EQ(book.next_for("honest"), 0u);
  EXPECT_EQ(book.next_for("honest"), 1u);
  EXPECT_FALSE(book.next_for("honest"));
}

TEST(LeaseBook, RemembersWhoWasAsked) {
  Batch b;
  LeaseBook book;
  book.open(b.tasks);
  const std::size_t index = *book.next_for("a");
  book.leased(index, "a");
  EXPECT_TRUE(book.was_asked(index, "a"));
  EXPECT_FALSE(book.was_asked(index, "b"));
  book.open(b.tasks);  // a new batch forgets
  EXPECT_FALSE(book.was_asked(index, "a"));
}

}  // namespace
}  // namespace bipedevo
