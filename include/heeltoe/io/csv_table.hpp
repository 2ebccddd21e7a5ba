// Reading a CSV file with a header row into columns of text, for the readers of heeltoe's own outputs (heeltoe
// view reads a run's state and event files). RFC 4180 as CsvWriter writes it: fields are quoted when they hold a
// comma, a quote or a line break, a quote inside is doubled; lines end in \n or \r\n. Every error names the file and
// the line (and the column, for a field), so that a broken or foreign file is refused in words.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace heeltoe {

// The size limit of a CSV input (bytes): a 20 s walking run is 1.6 MB, a million rows of 60 columns about 1 GB.
constexpr std::size_t kCsvFileLimit = std::size_t(1) << 30;   // 1 GiB

class CsvTable {
 public:
  // Parses `text`; `source` names it in messages. Throws Error for an empty text, an empty or repeated column
  // name, a row with more or fewer fields than the header, an unclosed quote, text after a closing quote.
  CsvTable(const std::string& text, const std::string& source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  // Column index of `name`, or −1.
  int column(const std::string& name) const;
  bool has(const std::string& name) const { return column(name) >= 0; }
  // Field `c` of row `r` (both in range).
  const std::string& text(std::size_t r, int c) const { return rows_[r][static_cast<std::size_t>(c)]; }
  // The line of the file where row r starts (the header is line 1).
  long line(std::size_t r) const { return lines_[r]; }

  // Column `name` as finite numbers: Error "<file>: no column '<name>' (<why>)" when it is missing, and
  // "<file>, line L, column '<name>': '<text>' is not a number" for a field that is empty, not a number, NaN or ±inf.
  std::vector<double> numbers(const std::string& name, const std::string& why) const;
  // Column `name` as text; Error when it is missing, saying why it is needed.
  std::vector<std::string> texts(const std::string& name, const std::string& why) const;

 private:
  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<long> lines_;
};

// Reads the file at `path` (at most kCsvFileLimit bytes) into a CsvTable; Error naming the path when it cannot be
// read, is a folder or is too large.
CsvTable read_csv_table(const std::string& path);

}  // namespace heeltoe
