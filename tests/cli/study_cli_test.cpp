// springbok study --quick and springbok audit, end to end through the binary.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("springbok_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

bool debian_matplotlib() { return std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0; }

TEST(StudyCli, QuickStudyWritesEveryTableAndChart) {
  const fs::path dir = temp_dir("study");
  const bool plots = debian_matplotlib();
  const auto r = cli_test::springbok("study --quick --threads 2 --out " + dir.string() + (plots ? "" : " --no-plots"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"work_precision.csv", "orders.csv", "references.csv", "stability.csv", "fidelity.csv",
                           "fidelity_gaits.csv"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  if (plots) {
    for (const char* name : {"work_precision.png", "stability.png", "fidelity.png"})
      EXPECT_GT(fs::exists(dir / name) ? fs::file_size(dir / name) : 0u, 10000u) << name;
  }

  // every scene x method appears in the sweep, each point either ok with an error or diverged
  const auto points = read_csv(dir / "work_precision.csv");
  ASSERT_GT(points.size(), 1u);
  EXPECT_EQ(points[0][0], "scene");
  std::set<std::string> pairs;
  for (std::size_t i = 1; i < points.size(); ++i) {
    pairs.insert(points[i][0] + "/" + points[i][1]);
    EXPECT_TRUE(points[i][3] == "ok" ? !points[i][4].empty() : points[i][3] == "diverged") << i;
  }
  EXPECT_EQ(pairs.size(), 3u * 5u);
  // RK4 on the smooth scene converges at fourth order even in the quick sweep
  bool rk4_fitted = false;
  for (const auto& row : read_csv(dir / "orders.csv"))
    if (row[0] == "two_masses" && row[1] == "rk4") {
      rk4_fitted = row[2] == "yes" && std::abs(std::stod(row[3]) - 4.0) < 0.3;
    }
  EXPECT_TRUE(rk4_fitted);
  // six gaits; the reference row plus the quick sweep's two dts
  EXPECT_EQ(read_csv(dir / "fidelity_gaits.csv").size(), 1u + 6u);
  // header, reference, one chaos-floor draw, two dts
  EXPECT_EQ(read_csv(dir / "fidelity.csv").size(), 1u + 1u + 1u + 2u);
  EXPECT_NE(r.out.find("fitness fidelity: 6 random gaits"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(StudyCli, RefusesAnUnknownPart) {
  const auto r = cli_test::springbok("study --quick --only sideways --no-plots");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sideways"), std::string::npos) << r.err;
}

TEST(AuditCli, ReportsEveryCheckWithAVerdict) {
  const fs::path dir = temp_dir("audit");
  // the walking cube shortened to 1 s: settle 0.3 s, 0.7 s measured
  std::ifstream in(std::string(SPRINGBOK_SOURCE_DIR) + "/scenes/walking_cube.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "duration = 10.0";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "duration = 1.0");
  std::ofstream(dir / "short.toml") << text;

  const auto r = cli_test::springbok("audit " + (dir / "short.toml").string() + " --settle 0.3 --draws 2 --csv " +
                                     (dir / "audit.csv").string());
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.err;
  for (const char* check : {"baseline", "dt/4", "verlet", "spring noise", "normal=reaction", "verdict:"})
    EXPECT_NE(r.out.find(check), std::string::npos) << check << "\n" << r.out;
  const auto rows = read_csv(dir / "audit.csv");
  ASSERT_EQ(rows.size(), 1u + 5u);
  int failed = 0;
  for (std::size_t i = 2; i < rows.size(); ++i) failed += rows[i][8] == "no";
  EXPECT_EQ(r.exit_code, failed > 0 ? 4 : 0);
  fs::remove_all(dir);
}

TEST(AuditCli, RefusesASettleLongerThanTheRun) {
  const auto r = cli_test::springbok("audit " + std::string(SPRINGBOK_SOURCE_DIR) + "/scenes/walking_cube.toml --settle 20");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("settle"), std::string::npos) << r.err;
}

}  // namespace
