// Encodes and writes PNG files on a thread of its own, so that a run does
// not wait for zlib. At most `max_queued` pictures wait; submit blocks
// beyond that, which bounds memory when encoding is slower than rendering.
#pragma once
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "render/image.hpp"

namespace tinydem::render {

class PngWorker {
 public:
  explicit PngWorker(std::size_t max_queued = 2);
  ~PngWorker();  // writes what is queued, then stops; errors are dropped (call finish to see them)
  PngWorker(const PngWorker&) = delete;
  PngWorker& operator=(const PngWorker&) = delete;

  // Queues image for path. Rethrows the error of an earlier write, if any.
  void submit(std::string path, Image image);
  // Waits until every queued file is written; rethrows the first error.
  void finish();

 private:
  struct Job {
    std::string path;
    Image image;
  };
  void loop();

  std::size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started when the rest is ready
};

}  // namespace tinydem::render
