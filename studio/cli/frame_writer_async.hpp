// AsyncFrameWriter: runs another writer on a thread of its own, one frame in
// flight, so that the run steps on while a frame is written (issue 21: the
// PNG frames were two thirds of the output time). write() copies the
// snapshot and returns once the previous frame is done; the frames go to the
// inner writer in order and unchanged, so its files are byte-identical to a
// synchronous run. An error of the inner writer is thrown by the next
// write(), checkpoint() or finish(). Every call of the inner writer (its
// construction aside), its destruction included, runs on the thread: a GL
// context made there is used there only. finish() waits for its call.
// checkpoint() is not passed on: a checkpoint reads the caller's State, which
// steps on, and waiting for it would undo the overlap (run.h5's checkpoint
// follows every frame); wrap only writers that do not checkpoint (PNG).
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "frame_writer.hpp"

namespace flotsam::cli {

class AsyncFrameWriter final : public FrameWriter {
 public:
  explicit AsyncFrameWriter(std::unique_ptr<FrameWriter> inner);
  AsyncFrameWriter(const AsyncFrameWriter&) = delete;
  AsyncFrameWriter& operator=(const AsyncFrameWriter&) = delete;
  ~AsyncFrameWriter() override;  // waits for the frame in flight

  void write(const Snapshot& frame) override;
  std::size_t frames_written() const override { return frames_; }  // handed over
  void checkpoint(const State&, bool) override {}  // not passed on (above)
  void finish(std::string_view status) override;

 private:
  void wait_idle();                        // the call in flight is done; rethrows its error
  void submit(std::function<void()> job);  // after wait_idle: hand one call to the thread
  void work();                             // the thread

  std::unique_ptr<FrameWriter> inner_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Snapshot> frame_;    // the frame handed over (written only while idle)
  std::function<void()> job_;        // the call in flight, empty when idle
  std::exception_ptr error_;
  bool stop_ = false;
  std::size_t frames_ = 0;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace flotsam::cli
