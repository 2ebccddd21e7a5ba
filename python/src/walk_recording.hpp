// The samples of a walking run kept in memory, in the state CSV's layout, for NumPy and pandas (no CSV written).
#pragma once

#include <string>
#include <vector>

#include "heeltoe/scenarios/walk_run.hpp"

namespace heeltoe::python {

class WalkRecording {
 public:
  // keep_all: every sample (else only the last one, for a run's summary).
  explicit WalkRecording(bool keep_all) : keep_all_(keep_all) {}

  // One sample: t and its state CSV row's numbers (state_row_numbers: q, v, forces, com, energies, residuals).
  void add(const WalkSample& sample, const std::vector<double>& numbers);

  // The numeric columns of the state CSV (all but phase and stance) in its order, rows × columns row-major,
  // given the run's state_columns; moves the samples out.
  std::vector<double> numeric_table(const std::vector<std::string>& columns, std::vector<std::string>& names);
  // The same for the last sample only (empty before any sample).
  std::vector<double> last_row(const std::vector<std::string>& columns) const;

  size_t rows() const { return phase_.size(); }
  std::vector<std::string>& phase() { return phase_; }
  std::vector<std::string>& stance() { return stance_; }

 private:
  // Error unless the recorded rows are the numeric columns of `columns` (all but phase and stance); their names.
  void check_columns(const std::vector<std::string>& columns, std::vector<std::string>* names) const;

  bool keep_all_;
  size_t width_ = 0;
  std::vector<double> values_;   // rows × width_
  std::vector<double> last_;     // width_
  std::vector<std::string> phase_, stance_;
};

}  // namespace heeltoe::python
