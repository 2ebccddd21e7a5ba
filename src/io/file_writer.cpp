// Atomic output files (file_writer.hpp).
#include "heeltoe/io/file_writer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "heeltoe/core/error.hpp"
#include "heeltoe/io/temporary_files.hpp"

namespace heeltoe {

FileWriter::FileWriter(const std::string& path) : path_(path), temporary_(path + ".tmp" + std::to_string(::getpid())) {
  if (path.empty()) throw ArgumentError("an output path is empty");
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
    throw Error(path + ": exists and is not a regular file (" +
                (S_ISDIR(info.st_mode) ? "a folder" : "a device, pipe or socket") + "); heeltoe writes only regular files");
  temporary_slot_ = register_temporary(temporary_);
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (!file_) {
    unregister_temporary(temporary_slot_);
    throw Error(path + ": cannot create the file (" + std::strerror(errno) + ")");
  }
}

FileWriter::~FileWriter() {
  if (file_) std::fclose(file_);
  if (!committed_) std::remove(temporary_.c_str());
  unregister_temporary(temporary_slot_);
}

FileWriter& FileWriter::write(const char* data, std::size_t size) {
  if (!file_) throw Error(path_ + ": written after it was committed");
  if (size > 0 && std::fwrite(data, 1, size, file_) != size)
    throw Error(path_ + ": write failed (" + std::strerror(errno) + ")");
  bytes_ += static_cast<long long>(size);
  return *this;
}

void FileWriter::finish() {
  if (!file_) return;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw Error(path_ + ": write failed (" + std::strerror(errno) + ")");
}

void FileWriter::publish() {
  if (committed_) return;
  finish();
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw Error(path_ + ": cannot rename the finished file into place (" + std::strerror(errno) + ")");
  committed_ = true;
  unregister_temporary(temporary_slot_);
  temporary_slot_ = -1;
}

}  // namespace heeltoe
