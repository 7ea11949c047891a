// AsyncFrameWriter: the inner writer gets every frame, in order and
// unchanged, all its calls on one thread that is not the caller's (its
// destruction too), the caller's snapshot may change as soon as write()
// returns, checkpoints are not passed on (they would read the caller's
// state), and an error of the inner writer reaches the caller.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "frame_writer_async.hpp"
#include "sim/state.hpp"

using flotsam::Snapshot;
using flotsam::cli::AsyncFrameWriter;
using flotsam::cli::FrameWriter;

namespace {

// What the inner writer saw, read after the async writer is gone.
struct Seen {
  std::vector<double> times;
  std::vector<std::vector<float>> xs;
  std::vector<std::thread::id> threads;  // of each call, the destructor's last
  std::vector<std::string> calls;
};

class RecordingWriter final : public FrameWriter {
 public:
  RecordingWriter(Seen& seen, int fail_at) : seen_(seen), fail_at_(fail_at) {}
  ~RecordingWriter() override { seen_.threads.push_back(std::this_thread::get_id()); }
  void write(const Snapshot& frame) override {
    seen_.threads.push_back(std::this_thread::get_id());
    seen_.calls.push_back("write");
    if (static_cast<int>(seen_.times.size()) == fail_at_) throw std::runtime_error("disk full");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // slower than the caller
    seen_.times.push_back(frame.time);
    seen_.xs.push_back(frame.x);
  }
  std::size_t frames_written() const override { return seen_.times.size(); }
  void checkpoint(const flotsam::State&, bool run_end) override {
    seen_.threads.push_back(std::this_thread::get_id());
    seen_.calls.push_back(run_end ? "checkpoint end" : "checkpoint");
  }
  void finish(std::string_view status) override {
    seen_.threads.push_back(std::this_thread::get_id());
    seen_.calls.push_back("finish " + std::string(status));
  }

 private:
  Seen& seen_;
  int fail_at_;
};

TEST(AsyncFrameWriter, EveryFrameInOrderOnItsOwnThread) {
  Seen seen;
  {
    AsyncFrameWriter w(std::make_unique<RecordingWriter>(seen, -1));
    Snapshot s;
    for (int k = 0; k < 20; ++k) {
      s.time = 0.1 * k;
      s.x = {static_cast<float>(k), static_cast<float>(2 * k)};
      w.write(s);
      s.x.assign(2, -1.0f);  // the caller's snapshot changes at once: the copy is written
    }
    EXPECT_EQ(w.frames_written(), 20u);
    const flotsam::State state;
    w.checkpoint(state, true);
    w.finish("ok");
  }
  ASSERT_EQ(seen.times.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    EXPECT_DOUBLE_EQ(seen.times[static_cast<std::size_t>(k)], 0.1 * k);
    EXPECT_EQ(seen.xs[static_cast<std::size_t>(k)], (std::vector<float>{static_cast<float>(k), static_cast<float>(2 * k)}));
  }
  ASSERT_EQ(seen.calls.size(), 21u);  // no checkpoint
  EXPECT_EQ(seen.calls[20], "finish ok");
  ASSERT_EQ(seen.threads.size(), 22u);  // 21 calls and the destructor
  for (const std::thread::id& t : seen.threads) {
    EXPECT_EQ(t, seen.threads.front());
    EXPECT_NE(t, std::this_thread::get_id());
  }
}

TEST(AsyncFrameWriter, TheInnerWritersErrorReachesTheCaller) {
  Seen seen;
  AsyncFrameWriter w(std::make_unique<RecordingWriter>(seen, 1));
  Snapshot s;
  w.write(s);  // frame 0 written
  w.write(s);  // frame 1 fails on the thread ...
  EXPECT_THROW(
      {
        try {
          w.finish("ok");  // ... and its error comes out of the next call
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "disk full");
          throw;
        }
      },
      std::runtime_error);
  EXPECT_EQ(seen.times.size(), 1u);
}

}  // namespace
