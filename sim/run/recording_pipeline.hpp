#pragma once
// A run's bookkeeping beside its loop: trajectory.csv's rows and the adversaries'
// samples (sim/metrics/observation.hpp). The loop hands each over in a few nanoseconds;
// they are processed in batches, by a thread of their own (or, without one, whenever a
// batch fills), so that the physics step never waits on formatting numbers or on the
// tracking filters. Memory stays constant: two batches of fixed size.
//
// Every row and sample is processed in the order it was handed over, each observer over
// a whole batch at a time: the files and metrics are the same, thread or not.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sim/metrics/observation.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "sim/run/trajectory_recorder.hpp"

namespace protean::sim {

class RecordingPipeline {
 public:
  /// Rows go to `file` (and `table`, when given; without a file, rows are refused); samples
  /// to `record`'s observers. With `threaded`, a thread processes the batches; without,
  /// the loop does when one fills.
  RecordingPipeline(const std::optional<std::filesystem::path>& file, TrajectoryTable* table,
                    metrics::RunRecord& record, bool threaded);
  /// Stops the thread; the file is left as .part unless finish() committed it.
  ~RecordingPipeline();
  RecordingPipeline(const RecordingPipeline&) = delete;
  RecordingPipeline& operator=(const RecordingPipeline&) = delete;

  /// A trajectory row (its mode is copied: the view may die after the call).
  void row(const TrajectorySample& sample);
  /// A sample for the adversaries.
  void observe(const metrics::Observation& observation);

  /// The time of the first row that could not be written (disk full, a file size limit,
  /// the folder gone), once the loop has heard of it (at the next batch handed over);
  /// rows after it are dropped.
  std::optional<double> failed_row_t_s() const {
    if (!failed_seen_) return std::nullopt;
    return failed_t_s_;
  }

  /// Processes what is left and waits for it; then the record's observers are complete.
  /// With `commit`, renames trajectory.csv into place (throws on a write error).
  void finish(bool commit);

  /// Wall time the batches took to process, wherever they ran (s).
  double busy_s() const { return busy_s_; }
  /// Wall time the loop waited for the thread to take a batch (s): the thread was behind.
  double waited_s() const { return waited_s_; }

 private:
  struct Batch {
    std::vector<metrics::Observation> observations;
    std::vector<TrajectorySample> rows;
    std::vector<std::uint32_t> mode_ends;  ///< per row, where its mode ends in `modes`
    std::string modes;                     ///< the rows' modes, back to back
    bool empty() const { return observations.empty() && rows.empty(); }
    void clear();
  };
  static constexpr std::size_t kObservations = 1024;
  static constexpr std::size_t kRows = 256;

  void hand_over();
  void process(Batch& batch);
  void work();

  std::optional<TrajectoryRecorder> recorder_;
  metrics::RunRecord& record_;
  Batch filling_;                                ///< the loop's
  Batch pending_;                                ///< the thread's, while busy_
  alignas(64) std::atomic<bool> failed_{false};  ///< set by whoever processes the rows
  double failed_t_s_ = 0.0;                      ///< written before failed_ is set
  alignas(64) bool failed_seen_ = false;         ///< the loop's copy of failed_, read at each hand-over
  double busy_s_ = 0.0;
  double waited_s_ = 0.0;
  bool finished_ = false;

  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool busy_ = false;  ///< pending_ holds a batch the thread has not finished
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace protean::sim
