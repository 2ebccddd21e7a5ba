// The URDF loader on hostile input: huge trees (no recursion, linear time), files that are not URDFs, inertias at
// the edge of rounding, <mimic> joints, magnitudes that would overflow later. Each is refused with a message naming
// the file and the element, or loads.
#include <catch2/catch.hpp>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "heeltoe/io/text_file.hpp"
#include "heeltoe/io/urdf_visuals.hpp"
#include "test_models.hpp"

using namespace heeltoe;
using Catch::Contains;

namespace {

std::string chain_urdf(int links) {
  std::string xml = "<robot name='chain'>";
  const std::string inertial =
      "<inertial><mass value='1'/><inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial>";
  for (int i = 0; i <= links; ++i) xml += "<link name='l" + std::to_string(i) + "'>" + inertial + "</link>";
  for (int i = 0; i < links; ++i)
    xml += "<joint name='j" + std::to_string(i) + "' type='revolute'><parent link='l" + std::to_string(i) +
           "'/><child link='l" + std::to_string(i + 1) +
           "'/><origin xyz='0 0 0.01'/><axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
  return xml + "</robot>";
}

// CPU time of this thread (s): what the load costs, whatever else the machine runs.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// The fastest of three loads (CPU s).
double load_seconds(const std::string& xml) {
  double best = 1e9;
  for (int k = 0; k < 3; ++k) {
    const double start = cpu_seconds();
    const Model m = load_urdf_string(xml, Base::Fixed, "chain.urdf");
    best = std::min(best, cpu_seconds() - start);
  }
  return best;
}

std::string two_links(const std::string& child_inertial, const std::string& joint_extra = "",
                      const std::string& origin = "0 0 0") {
  return "<robot name='probe'><link name='a'/><link name='b'>" + child_inertial +
         "</link><joint name='j' type='revolute'><parent link='a'/><child link='b'/><origin xyz='" + origin +
         "'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/>" + joint_extra +
         "</joint></robot>";
}

std::string inertial(const std::string& mass, const std::string& xyz, const std::string& tensor) {
  return "<inertial><mass value='" + mass + "'/><origin xyz='" + xyz + "'/><inertia " + tensor + "/></inertial>";
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(HEELTOE_TEST_OUTPUT_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

TEST_CASE("a chain of 20 000 links loads without recursion, in time linear in its length", "[urdf]") {
  const std::string big = chain_urdf(20000), small = chain_urdf(5000);
  const Model model = load_urdf_string(big, Base::Fixed, "chain.urdf");
  CHECK(model.nv() == 20000);
  CHECK(model.parent(20000) == 19999);
  CHECK(model.joint_name(20000) == "j19999");
  const double t_big = load_seconds(big), t_small = load_seconds(small);
  INFO("5000 links: " << t_small << " s, 20000 links: " << t_big << " s");
  // Four times the links, four times the time (a quadratic loader takes sixteen). The bound is relative only: an
  // absolute one measured the machine (1.0 s of CPU read 1.2-1.4 s on a busy 2-core runner, loader unchanged).
  CHECK(t_big < 8.0 * t_small + 0.05);
}

TEST_CASE("files that are not URDF documents are named with what is wrong", "[urdf]") {
  const std::string folder = std::string(HEELTOE_TEST_OUTPUT_DIR);
  const auto error = [](const std::string& path) {
    try {
      load_urdf(path);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("/dev/zero"), Contains("'/dev/zero'") && Contains("larger than 64 MiB"));
  CHECK_THAT(error(folder), Contains(folder) && Contains("is a directory"));
  // A file one byte over the limit (sparse: nothing is written) is refused before it is read.
  const std::string huge = folder + "/huge.urdf";
  { std::ofstream(huge) << ""; }
  std::filesystem::resize_file(huge, kUrdfFileLimit + 1);
  CHECK_THAT(error(huge), Contains(huge) && Contains("larger than 64 MiB, the limit for a URDF file"));
  std::filesystem::remove(huge);
  const std::string scenario = std::string(HEELTOE_MODELS_DIR) + "/../scenarios/maeba_walk.scn";
  CHECK_THAT(error(scenario), Contains(scenario) && Contains("is not XML: it starts with '#"));
  CHECK_THAT(error(write_file("binary.urdf", std::string("\x7f" "ELF\x02\x01\x00\x00", 8))),
             Contains("binary.urdf") && Contains("binary data"));
  CHECK_THAT(error(write_file("blank.urdf", " \n\t\n")), Contains("blank.urdf") && Contains("is empty"));
  CHECK_THROWS_WITH(load_urdf_string("robot: {links: 3}", Base::Fixed, "robot.yaml"),
                    Contains("robot.yaml") && Contains("is not XML"));
  // A UTF-8 byte-order mark before the document is fine.
  CHECK(load_urdf_string("\xEF\xBB\xBF" + two_links(""), Base::Fixed, "bom.urdf").nv() == 1);
}

TEST_CASE("elements nested deeper than any URDF are refused before the recursive XML parser sees them", "[urdf]") {
  std::string xml = "<robot name='deep'>";
  for (int i = 0; i < 100000; ++i) xml += "<a>";
  CHECK_THROWS_WITH(load_urdf_string(xml, Base::Fixed, "deep.urdf"),
                    Contains("deep.urdf") && Contains("nests elements more than 200 deep"));
  // The visual geometry reader (heeltoe view) parses through the same checks.
  CHECK_THROWS_WITH(read_urdf_drawing(xml, "deep.urdf"),
                    Contains("deep.urdf") && Contains("nests elements more than 200 deep"));
  CHECK_THROWS_WITH(read_urdf_drawing("robot: {links: 3}", "robot.yaml"),
                    Contains("robot.yaml") && Contains("is not XML"));
}

TEST_CASE("URDF parses in several threads keep their own urdfdom messages", "[urdf]") {
  // urdfdom reports through one process-wide handler: the model loader and the visual geometry reader swap it under
  // one lock, so that a broken file's message reaches its own exception while other threads parse.
  const std::string broken = "<robot name='broken'><link name='a'><inertial><mass value='heavy'/></inertial></link></robot>";
  const std::string fine = two_links("");
  std::vector<std::string> messages(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int i = 0; i < 50; ++i) {
        if (k % 2 == 1) {
          (void)read_urdf_drawing(fine, "fine.urdf");
          continue;
        }
        try {
          load_urdf_string(broken, Base::Fixed, "broken" + std::to_string(k) + ".urdf");
        } catch (const ModelError& e) {
          if (i == 0 || messages[k] == e.what()) messages[k] = e.what();
          else messages[k] = "changed: " + std::string(e.what());
        }
      }
    });
  for (std::thread& t : threads) t.join();
  for (int k : {0, 2}) {
    CHECK_THAT(messages[k], Contains("broken" + std::to_string(k) + ".urdf") && Contains("mass"));
    CHECK_THAT(messages[k], !Contains("changed"));
  }
}

TEST_CASE("inertia checks tolerate rounding relative to the link's size, and refuse real errors", "[urdf]") {
  // iCub's l_ankle_2: a point mass printed with ixz = 1.35525e-20 (principal moments ±1.4e-20 kg m²).
  const std::string icub = inertial("0.2675", "0.008 0 0.0553",
                                    "ixx='0' ixy='0' ixz='1.35525e-20' iyy='0' iyz='0' izz='0'");
  CHECK(load_urdf_string(two_links(icub), Base::Fixed, "icub.urdf").total_mass() == Approx(0.2675));
  // A small link whose tensor is wrong by a thousandth of its size is still refused.
  const std::string small = inertial("0.001", "0 0 0", "ixx='1e-9' ixy='0' ixz='0' iyy='1e-9' iyz='0' izz='-1e-12'");
  CHECK_THROWS_WITH(load_urdf_string(two_links(small), Base::Fixed, "small.urdf"),
                    Contains("small.urdf") && Contains("link 'b'") && Contains("not positive semidefinite"));
  const std::string flat = inertial("0.001", "0 0 0", "ixx='1e-9' ixy='0' ixz='0' iyy='1e-9' iyz='0' izz='2.001e-9'");
  CHECK_THROWS_WITH(load_urdf_string(two_links(flat), Base::Fixed, "flat.urdf"), Contains("triangle inequality"));
}

TEST_CASE("magnitudes that would overflow later, and mass-less inertia, are refused at load", "[urdf]") {
  const std::string unit = "ixx='0.1' ixy='0' ixz='0' iyy='0.1' iyz='0' izz='0.1'";
  struct Case {
    std::string xml, message;
  };
  const Case cases[] = {
      {two_links(inertial("1e308", "0 0 0", unit)), "link 'b': mass 1e+308 kg is above the limit"},
      {two_links(inertial("1", "1e308 0 0", unit)), "link 'b': centre of mass 1e+308 m"},
      {two_links(inertial("1", "0 0 0", "ixx='1e308' ixy='0' ixz='0' iyy='1e308' iyz='0' izz='1e308'")),
       "link 'b': inertia entry 1e+308"},
      {two_links(inertial("1", "0 0 0", unit), "", "0 1e308 0"), "joint 'j': origin 1e+308 m"},
      {two_links(inertial("1", "0 0 0", unit), "<dynamics damping='1e308'/>"), "joint 'j': damping 1e+308"},
      {two_links(inertial("0", "0 0 0", unit)), "link 'b': zero mass with a nonzero inertia tensor"},
  };
  for (const Case& c : cases) {
    INFO(c.message);
    CHECK_THROWS_WITH(load_urdf_string(c.xml, Base::Fixed, "huge.urdf"), Contains("huge.urdf") && Contains(c.message));
  }
  // Bolt's feet (mass printed as 0, inertia 8.4e-7 kg m²) load as written when asked, and the report says so.
  UrdfOptions as_written;
  as_written.massless_inertia_as_written = true;
  UrdfReport report;
  CHECK(load_urdf_string(two_links(inertial("0", "0 0 0", unit)), Base::Fixed, "bolt.urdf", as_written, &report)
            .nv() == 1);
  CHECK(report.massless_inertia == std::vector<std::string>{"b"});
}

TEST_CASE("<mimic> joints are refused unless loaded as independent, and a mimic of a missing joint never loads", "[urdf]") {
  const std::string missing = two_links("", "<mimic joint='ghost' multiplier='2'/>");
  UrdfOptions independent;
  independent.mimic_as_independent = true;
  for (const UrdfOptions& options : {UrdfOptions(), independent})
    CHECK_THROWS_WITH(load_urdf_string(missing, Base::Fixed, "mimic.urdf", options),
                      Contains("mimic.urdf") && Contains("joint 'j' mimics joint 'ghost', which does not exist"));
  const std::string self = two_links("", "<mimic joint='j'/>");
  CHECK_THROWS_WITH(load_urdf_string(self, Base::Fixed, "mimic.urdf"), Contains("mimic_as_independent"));
  UrdfReport report;
  CHECK(load_urdf_string(self, Base::Fixed, "mimic.urdf", independent, &report).nv() == 1);
  CHECK(report.independent_mimics == std::vector<std::string>{"j (mimics j)"});
}
