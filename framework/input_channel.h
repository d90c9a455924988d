// InputChannel: the lock-free hand-over of run-time input values from one command thread to the
// control thread (docs/realtime-api.md, the threading contract).
//
// Controller::set_input must be called from the thread that calls step(), between steps. A program
// whose commands come from another thread (a planner, a ROS callback, a GUI) pushes them into an
// InputChannel there, and the control thread drains the channel into the controller before each
// step. It is a single-producer single-consumer ring of fixed capacity, allocated at construction:
// try_push never blocks and never allocates (false when full), drain_into never blocks and never
// allocates. Exactly one thread may push and exactly one (the control thread) may drain.
//
//   InputChannel channel(64);                        // before the threads start
//   // command thread:  channel.try_push(goal_id, values);
//   // control thread:  channel.drain_into(controller); controller.step(robot, sensors, dt);
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "framework/controller.h"
#include "framework/graph_input.h"
#include "framework/types.h"

namespace mvdc {

class InputChannel {
 public:
  /// The most doubles one value carries: an axis vector plus one (a trajectory goal's duration).
  static constexpr int kMaxValues = kMaxAxes + 1;

  /// One value handed over: as Controller::set_input(id, values, ramp_time) takes it.
  struct Record {
    InputId id;
    int size = 0;
    std::array<double, kMaxValues> values{};
    double ramp_time = 0.0;  ///< s
  };

  /// Room for `capacity` values not yet drained (at least 1).
  explicit InputChannel(std::size_t capacity)
      : slots_(capacity > 0 ? capacity
                            : throw std::invalid_argument("an InputChannel needs a capacity of at least 1")) {}
  InputChannel(const InputChannel&) = delete;
  InputChannel& operator=(const InputChannel&) = delete;

  std::size_t capacity() const { return slots_.size(); }

  /// Command thread: queues a value for Controller::set_input. Returns false, and queues nothing,
  /// when the channel is full or `values` has more than kMaxValues doubles. Never blocks or
  /// allocates. The value is checked when it is drained (set_input's checks).
  bool try_push(InputId id, std::span<const double> values, double ramp_time = 0.0) {
    if (values.size() > static_cast<std::size_t>(kMaxValues)) return false;
    const std::uint64_t head = head_.load(std::memory_order_relaxed);                 // only this thread writes it
    if (head - tail_.load(std::memory_order_acquire) >= slots_.size()) return false;  // full
    Record& r = slots_[static_cast<std::size_t>(head % slots_.size())];
    r.id = id;
    r.size = static_cast<int>(values.size());
    std::copy(values.begin(), values.end(), r.values.begin());
    r.ramp_time = ramp_time;
    head_.store(head + 1, std::memory_order_release);  // publishes the record
    return true;
  }

  /// Control thread, between steps: hands every value queued so far to `controller.set_input`, in
  /// the order pushed. Returns how many it accepted; the ones it refused (wrong size, not finite,
  /// a bad ramp) are counted in rejected(). Never blocks or allocates.
  int drain_into(Controller& controller) {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);  // only this thread writes it
    const std::uint64_t head = head_.load(std::memory_order_acquire);  // sees the records before it
    int applied = 0;
    for (std::uint64_t k = tail; k != head; ++k) {
      const Record& r = slots_[static_cast<std::size_t>(k % slots_.size())];
      if (controller.set_input(r.id, std::span<const double>(r.values.data(), static_cast<std::size_t>(r.size)),
                               r.ramp_time))
        ++applied;
      else rejected_.fetch_add(1, std::memory_order_relaxed);
    }
    tail_.store(head, std::memory_order_release);  // frees the slots for the producer
    return applied;
  }

  /// Values drain_into handed over and set_input refused, since construction.
  std::uint64_t rejected() const { return rejected_.load(std::memory_order_relaxed); }

 private:
  std::vector<Record> slots_;
  alignas(64) std::atomic<std::uint64_t> head_{0};  ///< values pushed (written by the producer)
  alignas(64) std::atomic<std::uint64_t> tail_{0};  ///< values drained (written by the consumer)
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace mvdc
