// Shared by the subcommands that write control runs: the t, q.<joint>, v.<joint>, q_d.<joint>, tau.<joint> layout on
// heeltoe's atomic CsvWriter, and option parsing with clear errors.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/io/csv_writer.hpp"

namespace heeltoe::cli {

// The control-run layout: t, q.<joint>…, v.<joint>…, q_d.<joint>…, tau.<joint>….
inline std::vector<std::string> control_columns(const std::vector<std::string>& joints) {
  std::vector<std::string> columns = {"t"};
  for (const char* prefix : {"q.", "v.", "q_d.", "tau."})
    for (const std::string& j : joints) columns.push_back(prefix + j);
  return columns;
}
inline void write_control_rows(CsvWriter& out, const std::vector<ControlSample>& samples) {
  for (const ControlSample& s : samples) {
    out.number(s.t);
    for (const VectorX* x : {&s.q, &s.v, &s.q_desired, &s.tau})
      for (Eigen::Index i = 0; i < x->size(); ++i) out.number((*x)[i]);
    out.end_row();
  }
}

// "<option> needs a value" / "… needs a number, got '…'" (main prefixes the command's name).
inline std::string option_value(int argc, char** argv, int& i) {
  if (i + 1 >= argc) throw ArgumentError(std::string(argv[i]) + " needs a value");
  return argv[++i];
}
inline double option_number(int argc, char** argv, int& i) {
  const std::string option = argv[i];
  const std::string text = option_value(argc, argv, i);
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x))
    throw ArgumentError(option + " needs a number, got '" + text + "'");
  return x;
}
inline double option_positive(int argc, char** argv, int& i) {
  const std::string option = argv[i];
  const double x = option_number(argc, argv, i);
  if (!(x > 0.0)) throw ArgumentError(option + " must be positive");
  return x;
}
// A comma-separated list of numbers.
inline std::vector<double> option_list(int argc, char** argv, int& i) {
  const std::string option = argv[i];
  const std::string text = option_value(argc, argv, i);
  std::vector<double> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x))
      throw ArgumentError(option + " needs comma-separated numbers, got '" + text + "'");
    out.push_back(x);
    start = comma + 1;
  }
  return out;
}

}  // namespace heeltoe::cli
