// The horopter program's top level (apps/horopter/dispatch.hpp) on a table in
// which some subcommands' modules were not built: --help lists only the
// built ones, invoking a missing one names its module and returns 2, a built
// one gets (argc - 1, argv + 1) with argv[0] = "horopter <sub>"; --version,
// unknown subcommands and options. And the progress lines
// (apps/horopter/progress.hpp).
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dispatch.hpp"
#include "progress.hpp"

namespace {

std::vector<std::string> g_seen;  // the argv a subcommand was given
int record(int argc, char** argv) {
  g_seen.assign(argv, argv + argc);
  return argv[argc] == nullptr ? 7 : 8;
}

const horopter::cli::Subcommand kTable[] = {
    {"sim", "sim", "Render a scene file", &record},
    {"visual-space", "binocular", "Cyclopean view and voxel grid", &record},
    {"retina", "binocular", "Cortical maps", nullptr},
    {"landmarks", "recognition", "Cascades", nullptr},
};

struct Outcome {
  int status;
  std::string out, err;
};
Outcome run(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::ostringstream out, err;
  const int s = horopter::cli::dispatch(kTable, "1.2.3", static_cast<int>(args.size()), argv.data(), out, err);
  return {s, out.str(), err.str()};
}

TEST(HoropterDispatch, HelpListsTheBuiltSubcommandsOnly) {
  const Outcome r = run({"horopter", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("sim"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Render a scene file"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("visual-space"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("retina"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("landmarks"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Cortical maps"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(HoropterDispatch, MissingModuleNamesItAndExits2) {
  g_seen.clear();
  const Outcome r = run({"horopter", "retina", "--image", "x.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "horopter retina: needs the binocular module (not built: HOROPTER_ENABLE_MODULES)\n");
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(g_seen.empty());
  const Outcome l = run({"horopter", "landmarks", "--help"});
  EXPECT_EQ(l.status, 2);
  EXPECT_EQ(l.err, "horopter landmarks: needs the recognition module (not built: HOROPTER_ENABLE_MODULES)\n");
}

TEST(HoropterDispatch, SubcommandGetsItsArgumentsAndName) {
  g_seen.clear();
  const Outcome r = run({"horopter", "visual-space", "--left", "a b.png", "--help"});
  EXPECT_EQ(r.status, 7);  // the subcommand's status, argv null-terminated
  EXPECT_EQ(g_seen, (std::vector<std::string>{"horopter visual-space", "--left", "a b.png", "--help"}));
  g_seen.clear();
  EXPECT_EQ(run({"horopter", "sim"}).status, 7);
  EXPECT_EQ(g_seen, (std::vector<std::string>{"horopter sim"}));
}

TEST(HoropterDispatch, VersionUnknownAndNothing) {
  const Outcome v = run({"horopter", "--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, "horopter 1.2.3\n");
  const Outcome u = run({"horopter", "simulate"});
  EXPECT_EQ(u.status, 2);
  EXPECT_EQ(u.err, "horopter: unknown subcommand 'simulate' (horopter --help lists them)\n");
  const Outcome o = run({"horopter", "--frobnicate"});
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err.rfind("horopter: error: ", 0), 0u) << o.err;
  const Outcome n = run({"horopter"});
  EXPECT_EQ(n.status, 2);
  EXPECT_NE(n.err.find("visual-space"), std::string::npos) << n.err;
}

TEST(HoropterProgress, LinesRateEtaAndFinal) {
  std::ostringstream o;
  horopter::cli::Progress p("horopter sim", 10, "frames", false, o, false, 0.5);
  p.update(1, 0.25);   // the first unit: a line
  p.update(2, 0.5);    // 0.25 s later: none
  p.update(4, 1.0);    // 0.75 s after the first: a line
  p.update(10, 1.2);   // 0.2 s later: none
  p.finish_at(2.0, "; written to out");
  EXPECT_EQ(o.str(),
            "horopter sim: 1/10 frames, 4.00 frames/s, ETA 2.2 s\n"
            "horopter sim: 4/10 frames, 4.00 frames/s, ETA 1.5 s\n"
            "horopter sim: 10 frames in 2.0 s (5.00 frames/s); written to out\n");
  std::ostringstream q;
  horopter::cli::Progress quiet("horopter slam", 10, "frames", true, q, false);
  quiet.update(5, 1.0);
  quiet.finish_at(2.0);
  EXPECT_TRUE(q.str().empty());
  EXPECT_EQ(horopter::cli::human_seconds(200), "3 min 20 s");
  EXPECT_EQ(horopter::cli::human_seconds(24.4), "24 s");
  EXPECT_EQ(horopter::cli::human_seconds(3 * 3600 + 5 * 60), "3 h 05 min");
  EXPECT_EQ(horopter::cli::human_seconds(-1), "?");
}

}  // namespace
