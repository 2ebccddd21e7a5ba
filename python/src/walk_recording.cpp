#include "walk_recording.hpp"

#include <algorithm>

#include "heeltoe/core/error.hpp"

namespace heeltoe::python {

void WalkRecording::add(const WalkSample& s, const std::vector<double>& numbers) {
  if (width_ == 0) {
    width_ = 1 + numbers.size();
    last_.resize(width_);
  }
  if (1 + numbers.size() != width_) throw Error("WalkRecording: a sample's row changed its width");
  // The row: t, then the state CSV's numbers.
  last_[0] = s.time;
  std::copy(numbers.begin(), numbers.end(), last_.begin() + 1);
  if (keep_all_) {
    values_.insert(values_.end(), last_.begin(), last_.end());
    phase_.push_back(s.phase);
    stance_.push_back(s.stance);
  }
}

void WalkRecording::check_columns(const std::vector<std::string>& columns, std::vector<std::string>* names) const {
  // Every state CSV column but phase and stance (columns 1 and 2) is a recorded number, in order.
  if (columns.size() != width_ + 2) throw Error("WalkRecording: the state columns do not match the samples");
  if (!names) return;
  names->clear();
  for (size_t c = 0; c < columns.size(); ++c)
    if (c != 1 && c != 2) names->push_back(columns[c]);
}

std::vector<double> WalkRecording::numeric_table(const std::vector<std::string>& columns,
                                                 std::vector<std::string>& names) {
  if (width_ == 0) {
    names.clear();
    return {};
  }
  check_columns(columns, &names);
  std::vector<double> table = std::move(values_);
  values_ = {};
  return table;
}

std::vector<double> WalkRecording::last_row(const std::vector<std::string>& columns) const {
  if (width_ == 0) return {};
  check_columns(columns, nullptr);
  return last_;
}

}  // namespace heeltoe::python
