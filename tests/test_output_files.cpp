// A run's files checked before it starts (OutputPlan), and its CSV outputs published all together or not at all.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "heeltoe/core/error.hpp"
#include "heeltoe/io/csv_writer.hpp"
#include "heeltoe/io/output_files.hpp"
#include "test_folders.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;

using test::fresh_folder;

std::string plan_error(const heeltoe::OutputPlan& plan) {
  try {
    plan.check();
  } catch (const heeltoe::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("output plan: regular files only, no input overwritten, no file shared by two outputs", "[io]") {
  const std::string folder = fresh_folder("output_plan");
  const std::string input = folder + "/robot.urdf";
  std::ofstream(input) << "<robot/>";
  {
    heeltoe::OutputPlan plan;
    plan.input(input, "--urdf");
    plan.output(folder + "/a.csv", "--state-csv");
    plan.output(folder + "/b.csv", "--events-csv");
    CHECK(plan_error(plan).empty());
  }
  {
    heeltoe::OutputPlan plan;
    plan.output(folder + "/a.csv", "--state-csv");
    plan.output(folder + "/./a.csv", "--events-csv");
    CHECK_THAT(plan_error(plan), Contains("--events-csv") && Contains("is also --state-csv") &&
                                     Contains("two outputs cannot share a file"));
  }
  {
    heeltoe::OutputPlan plan;
    plan.input(input, "--urdf");
    plan.output(folder + "/../output_plan/robot.urdf", "--output");
    CHECK_THAT(plan_error(plan), Contains("is the input --urdf"));
  }
  for (const char* bad : {"/dev/null", "/tmp"}) {
    heeltoe::OutputPlan plan;
    plan.output(bad, "--output");
    CHECK_THAT(plan_error(plan), Contains(std::string("--output '") + bad + "'"));
  }
}

TEST_CASE("CSV writer: refuses targets that are not regular files, and commit_together publishes all or none", "[io]") {
  CHECK_THROWS_WITH(heeltoe::CsvWriter("/dev/null", {"a"}), Contains("/dev/null: exists and is not a regular file"));
  const std::string folder = fresh_folder("commit_together");
  const std::string first = folder + "/first.csv", second = folder + "/second.csv";
  {
    heeltoe::CsvWriter a(first, {"x"}), b(second, {"y"});
    a.number(1.0).end_row();
    b.number(2.0).end_row();
    // The second target becomes a folder after the checks: its rename fails, and the first is taken back.
    fs::create_directories(second);
    CHECK_THROWS_WITH(heeltoe::commit_together({&a, &b}), Contains("second.csv"));
  }
  CHECK_FALSE(fs::exists(first));
  // Nothing else is left in the folder: no temporary files.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(folder)) entries += e.path().filename() != "second.csv";
  CHECK(entries == 0);
}
