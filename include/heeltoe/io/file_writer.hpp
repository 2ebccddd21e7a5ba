// One output file that is never left half-written (CsvWriter writes through one): the bytes go to a temporary file
// beside the target ("<path>.tmp<pid>", registered for removal on SIGINT and SIGTERM, temporary_files.hpp), which
// commit() renames onto the target. A writer destroyed without commit() removes its temporary file, so a failed run
// leaves no output. Only regular files are written: a target that exists and is anything else is refused.
#pragma once

#include <cstdio>
#include <string>

namespace heeltoe {

class FileWriter {
 public:
  // Opens the temporary file; Error naming the path when it cannot be created or the target is not a regular file.
  explicit FileWriter(const std::string& path);
  ~FileWriter();
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  FileWriter& write(const char* data, std::size_t size);
  FileWriter& write(const std::string& text) { return write(text.data(), text.size()); }
  // Flushes, closes (where a full disk shows) and renames onto the target; Error naming the path on failure.
  void commit() {
    finish();
    publish();
  }
  // The two halves of commit(): close the temporary file, then rename it (commit_together renames several files
  // only once all are closed).
  void finish();
  void publish();

  const std::string& path() const { return path_; }
  long long bytes() const { return bytes_; }

 private:
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
  int temporary_slot_ = -1;
  long long bytes_ = 0;
  bool committed_ = false;
};

}  // namespace heeltoe
