#include "device/hand/sample_queue.h"

#include <stdexcept>

namespace ballcloth::device {

SampleQueue::SampleQueue(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("a sample queue needs room for one sample");
}

void SampleQueue::push(const Sample& s, std::optional<PlantTruth> truth) {
  std::lock_guard lock(mutex_);
  if (samples_.size() >= capacity_) {
    samples_.pop_front();
    ++dropped_;
  }
  samples_.push_back({s, std::move(truth)});
}

std::size_t SampleQueue::takeAll(std::vector<Sample>& out) {
  std::lock_guard lock(mutex_);
  const std::size_t n = samples_.size();
  out.reserve(out.size() + n);
  for (Entry& e : samples_) out.push_back(e.sample);
  samples_.clear();
  return n;
}

std::size_t SampleQueue::takeAll(std::vector<Sample>& out,
                                 std::vector<std::optional<PlantTruth>>& truth) {
  std::lock_guard lock(mutex_);
  const std::size_t n = samples_.size();
  out.reserve(out.size() + n);
  truth.reserve(truth.size() + n);
  for (Entry& e : samples_) {
    out.push_back(e.sample);
    truth.push_back(std::move(e.truth));
  }
  samples_.clear();
  return n;
}

void SampleQueue::clear() {
  std::lock_guard lock(mutex_);
  samples_.clear();
  dropped_ = 0;
}

std::size_t SampleQueue::size() const {
  std::lock_guard lock(mutex_);
  return samples_.size();
}

long SampleQueue::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace ballcloth::device
