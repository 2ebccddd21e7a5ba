// CSV input (csv_table.hpp).
#include "heeltoe/io/csv_table.hpp"

#include <cmath>
#include <cstdlib>
#include <unordered_set>

#include "heeltoe/core/error.hpp"
#include "heeltoe/io/text_file.hpp"

namespace heeltoe {

namespace {

// A field as shown in a message: at most 40 characters.
std::string shown(const std::string& text) {
  return text.size() <= 40 ? text : text.substr(0, 40) + "...";
}

}  // namespace

CsvTable::CsvTable(const std::string& text, const std::string& source) : source_(source) {
  if (text.empty()) throw Error(source + ": the file is empty (a CSV file needs a header row)");
  // One pass over the text: the fields of the current record, the line where it started, the current line.
  std::vector<std::string> record;
  std::string field;
  bool have_header = false;
  long line = 1, record_line = 1;
  auto end_record = [&]() {
    record.push_back(std::move(field));
    field.clear();
    if (!have_header) {
      header_ = std::move(record);
      have_header = true;
      std::unordered_set<std::string> seen;
      for (std::size_t c = 0; c < header_.size(); ++c) {
        if (header_[c].empty()) throw Error(source + ", line 1: column " + std::to_string(c + 1) + " has no name");
        if (!seen.insert(header_[c]).second)
          throw Error(source + ", line 1: the column '" + shown(header_[c]) + "' appears twice");
      }
    } else {
      if (record.size() != header_.size())
        throw Error(source + ", line " + std::to_string(record_line) + ": " + std::to_string(record.size()) +
                    (record.size() == 1 ? " field" : " fields") + ", but the header has " +
                    std::to_string(header_.size()) + " columns");
      rows_.push_back(std::move(record));
      lines_.push_back(record_line);
    }
    record.clear();
  };
  const std::size_t n = text.size();
  bool in_record = false;   // a field or separator has been read since the last line break
  for (std::size_t i = 0; i < n;) {
    const char c = text[i];
    if (c == '"' && field.empty()) {
      // A quoted field: up to the closing quote; "" inside is one quote.
      const long opened = line;
      in_record = true;
      for (++i;; ++i) {
        if (i >= n) throw Error(source + ", line " + std::to_string(opened) + ": a quoted field is never closed");
        if (text[i] == '"') {
          if (i + 1 < n && text[i + 1] == '"') {
            field += '"';
            ++i;
            continue;
          }
          ++i;
          break;
        }
        if (text[i] == '\n') ++line;
        field += text[i];
      }
      if (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
        throw Error(source + ", line " + std::to_string(line) + ": text after the closing quote of a field");
      continue;
    }
    if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      in_record = true;
      ++i;
      continue;
    }
    if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < n && text[i + 1] == '\n') ++i;
      if (in_record) end_record();   // blank lines are skipped
      in_record = false;
      ++i;
      record_line = ++line;
      continue;
    }
    field += c;
    in_record = true;
    ++i;
  }
  if (in_record) end_record();   // a last line without its line break
  if (!have_header) throw Error(source + ": the file has no header row");
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return static_cast<int>(c);
  return -1;
}

std::vector<double> CsvTable::numbers(const std::string& name, const std::string& why) const {
  const int c = column(name);
  if (c < 0) throw Error(source_ + ": no column '" + name + "' (" + why + ")");
  std::vector<double> out(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const std::string& t = rows_[r][static_cast<std::size_t>(c)];
    char* end = nullptr;
    const double x = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(x))
      throw Error(source_ + ", line " + std::to_string(lines_[r]) + ", column '" + name + "': '" + shown(t) +
                  "' is not a finite number");
    out[r] = x;
  }
  return out;
}

std::vector<std::string> CsvTable::texts(const std::string& name, const std::string& why) const {
  const int c = column(name);
  if (c < 0) throw Error(source_ + ": no column '" + name + "' (" + why + ")");
  std::vector<std::string> out(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) out[r] = rows_[r][static_cast<std::size_t>(c)];
  return out;
}

CsvTable read_csv_table(const std::string& path) {
  std::string text, why;
  if (!read_text_file(path, kCsvFileLimit, "a CSV file", text, why)) throw Error(path + ": " + why);
  return CsvTable(text, path);
}

}  // namespace heeltoe
