#include "render/png_worker.hpp"

#include "render/png.hpp"

namespace tinydem::render {

PngWorker::PngWorker(std::size_t max_queued) : max_queued_(max_queued), thread_([this] { loop(); }) {}

PngWorker::~PngWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void PngWorker::submit(std::string path, Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  jobs_.push_back({std::move(path), std::move(image)});
  changed_.notify_all();
}

void PngWorker::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (jobs_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void PngWorker::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
    if (jobs_.empty()) return;  // stopping, nothing left
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    changed_.notify_all();  // room in the queue
    lock.unlock();
    std::exception_ptr error;
    try {
      write_file_atomically(job.path, encode_png(job.image));
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (error && !error_) error_ = error;
    changed_.notify_all();
  }
}

}  // namespace tinydem::render
