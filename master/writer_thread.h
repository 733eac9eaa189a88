// A thread of its own for work the caller need not wait for, one task at a time: the output
// files of a generation while the next one evaluates.
#pragma once

#include <ctime>

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace bipedevo {

class WriterThread {
 public:
  WriterThread();
  // Finishes the task in hand, then stops the thread. An error it throws is dropped: call
  // wait() first to see it.
  ~WriterThread();
  WriterThread(const WriterThread&) = delete;
  WriterThread& operator=(const WriterThread&) = delete;

  // Waits for the task in hand (rethrowing what it threw), then hands this one over.
  void run(std::function<void()> task);
  // Waits for the task in hand, if any; rethrows what it threw.
  void wait();
  // The thread's CPU time so far (its share of the process's).
  [[nodiscard]] double cpu_seconds() const;

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> task_;  // handed over, not yet taken by the thread
  bool busy_ = false;           // a task handed over and not finished
  std::exception_ptr error_;    // of the last task, until wait() rethrows it
  bool stopping_ = false;
  std::thread thread_;
  clockid_t cpu_clock_{};
};

}  // namespace bipedevo
