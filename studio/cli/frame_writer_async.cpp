#include "frame_writer_async.hpp"

#include <utility>

namespace flotsam::cli {

AsyncFrameWriter::AsyncFrameWriter(std::unique_ptr<FrameWriter> inner)
    : inner_(std::move(inner)), thread_([this] { work(); }) {}

AsyncFrameWriter::~AsyncFrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void AsyncFrameWriter::wait_idle() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !job_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void AsyncFrameWriter::submit(std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    job_ = std::move(job);
  }
  changed_.notify_all();
}

void AsyncFrameWriter::write(const Snapshot& frame) {
  wait_idle();
  frame_ = frame;  // the copy the thread writes while the run steps on
  submit([this] { inner_->write(*frame_); });
  ++frames_;
}

void AsyncFrameWriter::finish(std::string_view status) {
  wait_idle();
  submit([this, status] { inner_->finish(status); });
  wait_idle();
}

void AsyncFrameWriter::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stop_ || job_; });
    if (!job_) break;  // stopped, nothing in flight
    lock.unlock();
    std::exception_ptr error;
    try {
      job_();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error) error_ = error;
    job_ = nullptr;
    changed_.notify_all();
  }
  lock.unlock();
  inner_.reset();  // on this thread: a GL context made here goes here
}

}  // namespace flotsam::cli
