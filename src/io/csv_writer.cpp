#include "heeltoe/io/csv_writer.hpp"

#include <charconv>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// The column count; ArgumentError for none, before any file is made.
std::size_t checked_columns(const std::string& path, const std::vector<std::string>& columns) {
  if (path.empty()) throw ArgumentError("an output path is empty");
  // A header of no columns is an empty line, which reads back as one column with an empty name (found by fuzzing).
  if (columns.empty()) throw ArgumentError(path + ": a CSV file needs at least one column");
  return columns.size();
}

}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : columns_(checked_columns(path, columns)), file_(path) {
  buffer_.reserve(1 << 16);
  for (const std::string& c : columns) text(c);
  end_row();
  rows_ = 0;
}

void CsvWriter::field_separator() {
  if (fields_ > 0) buffer_ += ',';
  ++fields_;
}

CsvWriter& CsvWriter::number(double value) {
  field_separator();
  char digits[32];
  const auto result = std::to_chars(digits, digits + sizeof digits, value);
  buffer_.append(digits, result.ptr);
  return *this;
}

CsvWriter& CsvWriter::text(const std::string& value) {
  field_separator();
  if (value.find_first_of(",\"\n\r") == std::string::npos) {
    buffer_ += value;
    return *this;
  }
  buffer_ += '"';
  for (char c : value) {
    if (c == '"') buffer_ += '"';
    buffer_ += c;
  }
  buffer_ += '"';
  return *this;
}

void CsvWriter::end_row() {
  if (fields_ != columns_)
    throw ArgumentError(path() + ": a row has " + std::to_string(fields_) + " fields, the header " +
                        std::to_string(columns_));
  buffer_ += '\n';
  fields_ = 0;
  ++rows_;
  if (buffer_.size() > (1 << 16) - 4096) flush_buffer();
}

void CsvWriter::flush_buffer() {
  if (buffer_.empty()) return;
  file_.write(buffer_);
  buffer_.clear();
}

void CsvWriter::finish() {
  flush_buffer();
  file_.finish();
}

void CsvWriter::publish() {
  flush_buffer();
  file_.publish();
}

void commit_together(const std::vector<CsvWriter*>& writers) {
  for (CsvWriter* w : writers) w->finish();
  std::vector<const CsvWriter*> published;
  try {
    for (CsvWriter* w : writers) {
      w->publish();
      published.push_back(w);
    }
  } catch (const Error&) {
    // All or none: a file of this run next to a missing one would look like a whole run.
    for (const CsvWriter* w : published) std::remove(w->path().c_str());
    throw;
  }
}

}  // namespace heeltoe
