#include "dashboard/run_browser.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/error_of.h"

namespace bipedevo {
namespace {

namespace fs = std::filesystem;
using testing_support::error_of;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

const char* const kStats = "generation,best,mean,median,worst,evaluations,cache_hits,completed,fell,twisted,running,unstable,best_id\n";

class RunBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("bipedevo-runs-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    write(root_ / "ga-seed1" / "stats.csv", std::string(kStats) + "0,1.5,0.5,0.6,-0.1,200,0,0,100,0,100,0,3\n"
                                                                   "1,2.25,0.7,0.8,-0.1,200,0,10,90,0,100,0,7\n2,3,");
    write(root_ / "ga-seed1" / "best.json", R"({"controller": "global", "genes": []})");
    write(root_ / "ga-seed1" / "generations" / "0000.json", "{}");
    write(root_ / "ga-seed1" / "generations" / "0001.json", "{}");
    write(root_ / "study" / "map-seed2" / "qd.csv", "batch,evaluations,elites,coverage,qd_score,best,best_cell,inserted\n0,1000,3,0.01,7.5,3.9,12,3\n");
    write(root_ / "study" / "map-seed2" / "config.json", R"({"controller": "decoupled", "map_elites": {"seed": 2}})");
    write(root_ / "study" / "map-seed2" / "archive.json", R"({"batch": 0, "elites": [{"cell": 12, "fitness": 3.9, "genes": [0.5]}]})");
    write(root_ / "islands-seed3" / "stats.csv", "generation,best,mean,worst,evaluations,cache_hits,best_island,best_id\n0,1,0.5,0,600,0,1,4\n");
    write(root_ / "islands-seed3" / "islands" / "000" / "stats.csv", kStats);  // an island: part of its run, not a run
    write(root_ / "study" / "z-cmaes-seed4" / "stats.csv", std::string(kStats) + "0,0.5,0.1,0.1,0,16,0,0,16,0,0,0,9\n");
    write(root_ / "study" / "z-cmaes-seed4" / "cmaes.csv", "generation,evaluations,restart,lambda,sigma,axis_ratio,best_ever\n");
    write(root_ / "study" / "z-cmaes-seed4" / "config.json", R"({"controller": "decoupled", "ga": {"seed": 4}, "cmaes": {}})");
    // An island pool (islands of CMA-ES, no migration): no run at its top, each island one.
    write(root_ / "pool-seed5" / "islands.csv", "island,seed,best,best_id\n");
    write(root_ / "pool-seed5" / "islands" / "000" / "stats.csv", std::string(kStats) + "0,0.25,0.1,0.1,0,16,0,0,16,0,0,0,2\n");
    write(root_ / "pool-seed5" / "islands" / "000" / "cmaes.csv", "generation,evaluations,restart,lambda,sigma,axis_ratio,best_ever\n");
    write(root_ / "notes" / "readme.txt", "not a run");
    write(root_ / ".." / (root_.filename().string() + "-outside") / "stats.csv", kStats);
    fs::create_directory_symlink(root_.parent_path() / (root_.filename().string() + "-outside"), root_ / "linked");
  }
  void TearDown() override {
    fs::remove_all(root_);
    fs::remove_all(root_.parent_path() / (root_.filename().string() + "-outside"));
  }
  fs::path root_;
};

TEST_F(RunBrowser, ListsEveryRunUnderTheFolderAndEachIslandOfAPoolButNoIslandOfARunNorALinkedFolder) {
  const nlohmann::json runs = list_runs(root_);
  ASSERT_EQ(runs.size(), 5u) << runs.dump();
  EXPECT_EQ(runs[0]["path"], "ga-seed1");
  EXPECT_EQ(runs[0]["kind"], "ga");
  EXPECT_EQ(runs[0]["finished"], true);
  EXPECT_EQ(runs[0]["rows"], 2);  // the row being written is left out
  EXPECT_EQ(runs[0]["best"], 2.25);
  EXPECT_EQ(runs[0]["controller"], "global");  // from best.json: no config.json
  EXPECT_EQ(runs[1]["path"], "islands-seed3");
  EXPECT_EQ(runs[1]["kind"], "islands");
  EXPECT_EQ(runs[1]["finished"], false);
  EXPECT_EQ(runs[2]["path"], "pool-seed5/islands/000");
  EXPECT_EQ(runs[2]["kind"], "cmaes");
  EXPECT_EQ(runs[2]["best"], 0.25);
  EXPECT_EQ(runs[3]["path"], "study/map-seed2");
  EXPECT_EQ(runs[3]["kind"], "map-elites");
  EXPECT_EQ(runs[3]["controller"], "decoupled");
  EXPECT_EQ(runs[3]["seed"], 2);
  EXPECT_EQ(runs[4]["kind"], "cmaes");  // a GA's stats.csv, and cmaes.csv beside it
  EXPECT_EQ(runs[4]["seed"], 4);
  EXPECT_EQ(runs[4]["best"], 0.5);
}

TEST_F(RunBrowser, ARunsViewHoldsItsColumnsItsKeptGenerationsAndItsArchiveWithoutGenes) {
  const nlohmann::json ga = run_view(root_, run_folder_under(root_, "ga-seed1"));
  EXPECT_EQ(ga["columns"]["best"], nlohmann::json({1.5, 2.25}));
  EXPECT_EQ(ga["columns"]["fell"], nlohmann::json({100.0, 90.0}));
  EXPECT_EQ(ga["generations"], nlohmann::json({0, 1}));
  EXPECT_TRUE(ga["archive"].is_null());
  const nlohmann::json map = run_view(root_, run_folder_under(root_, "study/map-seed2"));
  EXPECT_EQ(map["kind"], "map-elites");
  EXPECT_EQ(map["columns"]["qd_score"], nlohmann::json({7.5}));
  ASSERT_EQ(map["archive"]["elites"].size(), 1u);
  EXPECT_FALSE(map["archive"]["elites"][0].contains("genes"));
}

TEST_F(RunBrowser, APathOutsideTheFolderIsRefusedNamingWhy) {
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, "../" + root_.filename().string() + "-outside"); }).find("'..'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, "ga-seed1/../../etc"); }).find("'..'"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, "/etc"); }).find("absolute"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, "linked"); }).find("symbolic link"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, "notes"); }).find("not a run folder"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, "nowhere"); }).find("no run folder"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, ""); }).find("no run named"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)run_folder_under(root_, "islands-seed3/./islands"); }).find("'.'"), std::string::npos);
  EXPECT_EQ(run_folder_under(root_, "study/map-seed2"), fs::canonical(root_ / "study" / "map-seed2"));
}

TEST_F(RunBrowser, AFileOfARunThatIsALinkIsRefused) {
  fs::create_symlink("/etc/passwd", root_ / "ga-seed1" / "config.json");
  EXPECT_NE(error_of([&] { (void)run_file(root_ / "ga-seed1", "config.json"); }).find("symbolic link"), std::string::npos);
  EXPECT_EQ(run_file(root_ / "ga-seed1", "stats.csv"), root_ / "ga-seed1" / "stats.csv");
}

}  // namespace
}  // namespace bipedevo
