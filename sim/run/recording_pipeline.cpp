#include "sim/run/recording_pipeline.hpp"

#include <chrono>
#include <stdexcept>

namespace protean::sim {

void RecordingPipeline::Batch::clear() {
  observations.clear();
  rows.clear();
  mode_ends.clear();
  modes.clear();
}

RecordingPipeline::RecordingPipeline(const std::optional<std::filesystem::path>& file, TrajectoryTable* table,
                                     metrics::RunRecord& record, bool threaded)
    : record_(record) {
  if (file) recorder_.emplace(*file, table);
  for (Batch* batch : {&filling_, &pending_}) {
    batch->observations.reserve(kObservations);
    batch->rows.reserve(kRows);
    batch->mode_ends.reserve(kRows);
    batch->modes.reserve(kRows * 16);
  }
  if (threaded) thread_ = std::thread([this] { work(); });
}

RecordingPipeline::~RecordingPipeline() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void RecordingPipeline::row(const TrajectorySample& sample) {
  if (!recorder_) throw std::logic_error("RecordingPipeline::row: a pipeline without a trajectory file");
  filling_.rows.push_back(sample);
  filling_.modes += sample.mode;
  filling_.mode_ends.push_back(static_cast<std::uint32_t>(filling_.modes.size()));
  if (filling_.rows.size() == kRows) hand_over();
}

void RecordingPipeline::observe(const metrics::Observation& observation) {
  filling_.observations.push_back(observation);
  if (filling_.observations.size() == kObservations) hand_over();
}

void RecordingPipeline::hand_over() {
  // The loop learns of a failed row here, once a batch, not by reading the thread's flag
  // at every row.
  failed_seen_ = failed_seen_ || failed_.load(std::memory_order_acquire);
  if (filling_.empty()) return;
  if (!thread_.joinable()) {
    process(filling_);
    filling_.clear();
    return;
  }
  std::unique_lock lock(mutex_);
  if (busy_) {
    const auto start = std::chrono::steady_clock::now();
    changed_.wait(lock, [this] { return !busy_; });
    waited_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  std::swap(filling_, pending_);
  busy_ = true;
  lock.unlock();
  changed_.notify_all();
  filling_.clear();  // the batch the thread finished: its buffers are reused
}

void RecordingPipeline::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return busy_ || stopping_; });
    if (!busy_) return;  // stopping, with nothing left
    lock.unlock();
    try {
      process(pending_);
    } catch (...) {
      // Held for finish(): the loop goes on, and the rest of the batches are dropped.
      if (!error_) error_ = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    changed_.notify_all();
  }
}

void RecordingPipeline::process(Batch& batch) {
  if (error_) return;
  const auto start = std::chrono::steady_clock::now();
  metrics::observe(record_, batch.observations);
  std::uint32_t mode_start = 0;
  for (std::size_t i = 0; i < batch.rows.size() && !failed_.load(std::memory_order_relaxed); ++i) {
    TrajectorySample& sample = batch.rows[i];
    sample.mode = std::string_view(batch.modes).substr(mode_start, batch.mode_ends[i] - mode_start);
    mode_start = batch.mode_ends[i];
    recorder_->record(sample);
    if (!recorder_->ok()) {
      failed_t_s_ = sample.t_s;
      failed_.store(true, std::memory_order_release);
    }
  }
  busy_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void RecordingPipeline::finish(bool commit) {
  if (finished_) return;
  finished_ = true;
  hand_over();
  if (thread_.joinable()) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !busy_; });
      stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  if (error_) std::rethrow_exception(error_);
  failed_seen_ = failed_.load();
  if (commit && !failed_seen_ && recorder_) recorder_->finish();
}

}  // namespace protean::sim
