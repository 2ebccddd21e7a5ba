// CSV output that is never left half-written: rows go to a temporary file beside the target, which commit() renames
// onto the target (atomic on one file system). A writer destroyed without commit() removes its temporary file, so a
// failed run leaves no output behind.
//
// Only regular files are written: a target that exists and is anything else (/dev/null, a folder, a pipe) is refused
// when the writer is made. While a temporary file exists it is registered for removal on SIGINT and SIGTERM
// (temporary_files.hpp). The outputs of one run appear together: commit_together() finishes every writer before it
// renames any.
//
// Numbers are written in the shortest form that reads back to the same double (std::to_chars); text fields are
// quoted only when they hold a comma, a quote or a line break (RFC 4180).
#pragma once

#include <string>
#include <vector>

#include "heeltoe/io/file_writer.hpp"

namespace heeltoe {

class CsvWriter {
 public:
  // Opens "<path>.tmp<pid>" and writes the header row. Throws Error naming the path if it cannot be created, and
  // ArgumentError for no columns.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);

  CsvWriter& number(double value);
  CsvWriter& text(const std::string& value);
  // Ends the row; throws ArgumentError if it does not have one field per column.
  void end_row();

  // Flushes, closes and renames onto the target path. Throws Error naming the path on failure.
  void commit() {
    finish();
    publish();
  }
  // The two halves of commit(): flush and close the temporary file (where a full disk shows), then rename it.
  void finish();
  void publish();

  const std::string& path() const { return file_.path(); }
  std::size_t columns() const { return columns_; }
  long rows() const { return rows_; }

 private:
  void field_separator();
  void flush_buffer();
  std::size_t columns_ = 0, fields_ = 0;   // columns_ first: checked before the file is opened
  FileWriter file_;                         // the temporary file and its rename
  std::string buffer_;
  long rows_ = 0;
};

// Finishes every writer, then renames each into place; when a rename fails, the outputs already renamed are removed
// too, so that a run leaves all its files or none. Throws Error naming the file at fault.
void commit_together(const std::vector<CsvWriter*>& writers);

}  // namespace heeltoe
