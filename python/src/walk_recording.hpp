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

  // One sample: t, q, v, per contact (n, t, heel, toe), com x z vx vz, energies, residuals.
  void add(const WalkSample& sample);

  // The numeric columns of the state CSV (all but phase and stance) in its order, rows × columns row-major,
  // given the run's state_columns; moves the samples out.
  std::vector<double> numeric_table(const std::vector<std::string>& columns, std::vector<std::string>& names);
  // The same for the last sample only (empty before any sample).
  std::vector<double> last_row(const std::vector<std::string>& columns) const;

  size_t rows() const { return phase_.size(); }
  std::vector<std::string>& phase() { return phase_; }
  std::vector<std::string>& stance() { return stance_; }

 private:
  // Indices into a recorded row of each numeric CSV column (t, q, v, forces of each contact: 2 for a point, 4 for a
  // sole, com, energies, residuals), found from the columns' names.
  std::vector<size_t> numeric_layout(const std::vector<std::string>& columns, std::vector<std::string>* names) const;

  bool keep_all_;
  size_t width_ = 0;
  int nq_ = 0, nv_ = 0, ncontacts_ = 0;
  std::vector<double> values_;   // rows × width_
  std::vector<double> last_;     // width_
  std::vector<std::string> phase_, stance_;
};

}  // namespace heeltoe::python
