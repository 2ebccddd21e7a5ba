// libFuzzer target: the CSV reader of heeltoe view (CsvTable) on any text, then every column as numbers and as text.
// Only heeltoe::Error may come out; every row it accepts has one field per column.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "heeltoe/core/error.hpp"
#include "heeltoe/io/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const heeltoe::CsvTable table(text, "fuzz.csv");
    for (const std::string& name : table.header()) {
      if (table.column(name) < 0) std::abort();
      try {
        if (table.numbers(name, "").size() != table.rows()) std::abort();
      } catch (const heeltoe::Error&) {
      }
      if (table.texts(name, "").size() != table.rows()) std::abort();
    }
  } catch (const heeltoe::Error&) {
  }
  return 0;
}
