// SampleQueue: the bounded queue between a hand's producer thread and its consumer
// (Hand::takeSamples()), the same for every hand. When it is full the oldest sample goes: a
// consumer that falls behind loses the past, never the present, and dropped() counts every loss so
// HandStatus::droppedFrames can say so. Thread-safe; push() never waits for the consumer.
//
// A simulated plant's truth (plant_truth.h) rides in the same entry as its sample, so the two
// are dropped and taken together; takeAll() without a truth vector leaves it behind.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

#include "device/hand/plant_truth.h"
#include "device/hand/sample.h"

namespace ballcloth::device {

class SampleQueue {
 public:
  // Throws std::invalid_argument when capacity is 0.
  explicit SampleQueue(std::size_t capacity);

  // Appends s (with its plant's truth, if any); when the queue already holds capacity() samples,
  // the oldest is dropped first.
  void push(const Sample& s, std::optional<PlantTruth> truth = std::nullopt);
  // Moves every queued sample, oldest first, to the end of out; returns how many.
  std::size_t takeAll(std::vector<Sample>& out);
  // The same, and appends each sample's truth (or none) to truth, one entry per sample.
  std::size_t takeAll(std::vector<Sample>& out, std::vector<std::optional<PlantTruth>>& truth);
  // Forgets the queued samples and the drop count (a hand that connects anew).
  void clear();

  std::size_t size() const;
  bool empty() const { return size() == 0; }
  std::size_t capacity() const { return capacity_; }
  // Samples dropped because the queue was full, since construction or the last clear().
  long dropped() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  struct Entry {
    Sample sample;
    std::optional<PlantTruth> truth;
  };
  std::deque<Entry> samples_;  // guarded by mutex_
  long dropped_ = 0;           // guarded by mutex_
};

}  // namespace ballcloth::device
