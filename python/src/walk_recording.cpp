#include "walk_recording.hpp"

#include "heeltoe/core/error.hpp"

namespace heeltoe::python {

void WalkRecording::add(const WalkSample& s) {
  if (width_ == 0) {
    nq_ = static_cast<int>(s.q.size());
    nv_ = static_cast<int>(s.v.size());
    ncontacts_ = static_cast<int>(s.forces.size());
    width_ = 1 + nq_ + nv_ + 4 * ncontacts_ + 8;
    last_.resize(width_);
  }
  // The row, in the recorded layout.
  double* row = last_.data();
  *row++ = s.time;
  for (int i = 0; i < nq_; ++i) *row++ = s.q[i];
  for (int i = 0; i < nv_; ++i) *row++ = s.v[i];
  for (const ContactForce& f : s.forces) {
    *row++ = f.normal;
    *row++ = f.tangential;
    *row++ = f.heel;
    *row++ = f.toe;
  }
  for (double x : {s.com.x(), s.com.z(), s.com_velocity.x(), s.com_velocity.z(), s.kinetic, s.potential,
                   s.residual.position, s.residual.velocity})
    *row++ = x;
  if (keep_all_) {
    values_.insert(values_.end(), last_.begin(), last_.end());
    phase_.push_back(s.phase);
    stance_.push_back(s.stance);
  }
}

std::vector<size_t> WalkRecording::numeric_layout(const std::vector<std::string>& columns,
                                                  std::vector<std::string>* names) const {
  // t, phase, stance, q.*, v.*, then each contact's f.<c>.n, f.<c>.t (and f.<c>.heel, f.<c>.toe for a sole), then 8.
  const size_t forces_begin = 3 + nq_ + nv_, forces_end = columns.size() - 8;
  if (columns.size() < forces_begin + 8) throw Error("WalkRecording: the state columns do not match the samples");
  std::vector<size_t> index{0};
  for (int i = 0; i < nq_ + nv_; ++i) index.push_back(1 + i);
  size_t recorded = 1 + nq_ + nv_;
  int contacts = 0;
  for (size_t c = forces_begin; c < forces_end; ++contacts, recorded += 4) {
    const std::string prefix = columns[c].substr(0, columns[c].size() - 1);   // "f.<name>."
    const bool sole = c + 2 < forces_end && columns[c + 2] == prefix + "heel";
    for (size_t k = 0; k < (sole ? 4u : 2u); ++k) index.push_back(recorded + k);
    c += sole ? 4 : 2;
  }
  if (contacts != ncontacts_) throw Error("WalkRecording: the state columns do not match the samples' contacts");
  for (size_t k = 0; k < 8; ++k) index.push_back(recorded + k);
  if (names) {
    names->clear();
    for (size_t c = 0; c < columns.size(); ++c)
      if (c != 1 && c != 2) names->push_back(columns[c]);
  }
  return index;
}

std::vector<double> WalkRecording::numeric_table(const std::vector<std::string>& columns,
                                                 std::vector<std::string>& names) {
  if (width_ == 0) {
    names.clear();
    return {};
  }
  const std::vector<size_t> index = numeric_layout(columns, &names);
  std::vector<double> table;
  table.reserve(rows() * index.size());
  for (size_t r = 0; r < rows(); ++r)
    for (size_t i : index) table.push_back(values_[r * width_ + i]);
  values_.clear();
  values_.shrink_to_fit();
  return table;
}

std::vector<double> WalkRecording::last_row(const std::vector<std::string>& columns) const {
  if (width_ == 0) return {};
  std::vector<double> row;
  for (size_t i : numeric_layout(columns, nullptr)) row.push_back(last_[i]);
  return row;
}

}  // namespace heeltoe::python
