// The Slurm scripts of footprint cluster submit: shards partition the runs, --array ranges name
// exactly the shards asked for, the task script's shell computes the same shard file name as the
// program (run through bash), the words are quoted for the shell, and both scripts parse (bash -n).
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "cli/cluster_scripts.hpp"

using namespace fp::cli;

namespace {

std::string shell(const std::string& script) {
  const std::string path = "/tmp/fp_cluster_test.sh";
  std::ofstream(path) << script;
  FILE* p = popen(("bash " + path + " 2>&1").c_str(), "r");
  std::string out;
  char b[256];
  while (p && fgets(b, sizeof b, p)) out += b;
  if (p) pclose(p);
  return out;
}

ClusterPlan plan(std::uint64_t runs, std::uint64_t tasks) {
  ClusterPlan p;
  p.name = "sweep";
  p.footprint = "/opt/fp it's/footprint";
  p.campaign = "/data/my campaign.yaml";
  p.dir = "/scratch/out dir";
  p.runs = runs;
  p.tasks = tasks;
  p.sets = {"campaign.seed=7", "campaign.name=a b"};
  p.partition = "compute";
  p.time = "2:00:00";
  p.cpus = 4;
  return p;
}

}  // namespace

TEST_CASE("shards partition the runs: every id in exactly one shard") {
  for (const auto& [runs, tasks] : {std::pair<std::uint64_t, std::uint64_t>{10, 3}, {1000, 1000}, {1001, 1000}, {7, 1}, {64, 5}}) {
    std::uint64_t total = 0;
    for (std::uint64_t k = 0; k < tasks; ++k) {
      std::uint64_t brute = 0;
      for (std::uint64_t id = 0; id < runs; ++id) brute += id % tasks == k;
      CHECK(shard_runs(runs, tasks, k) == brute);
      total += shard_runs(runs, tasks, k);
    }
    CHECK(total == runs);
  }
}

TEST_CASE("Slurm array ranges name exactly the shards asked for") {
  CHECK(array_ranges({0, 1, 2, 3}) == "0-3");
  CHECK(array_ranges({2}) == "2");
  CHECK(array_ranges({0, 2, 3, 5, 7, 8, 9}) == "0,2-3,5,7-9");
  CHECK(array_ranges({}).empty());
}

TEST_CASE("words are quoted for the shell") {
  for (const std::string w : {"plain", "it's", "a b", "$HOME", "\"q\"", "back\\slash", ""})
    CHECK(shell("printf '%s' " + shell_quote(w)) == w);
}

TEST_CASE("the task script computes the program's shard file name; both scripts parse") {
  for (const std::uint64_t tasks : {1u, 4u, 10u, 1000u}) {
    const ClusterPlan p = plan(5000, tasks);
    const std::vector<std::uint64_t> shards = tasks == 1 ? std::vector<std::uint64_t>{0} : std::vector<std::uint64_t>{0, tasks - 1};
    const std::string script = task_script(p, shards);
    // Its out= line, run by bash for the last shard.
    std::istringstream lines(script);
    std::string line, out_line;
    while (std::getline(lines, line))
      if (line.rfind("out=", 0) == 0) out_line = line;
    REQUIRE_FALSE(out_line.empty());
    CHECK(shell("shard=" + std::to_string(tasks - 1) + "\n" + out_line + "\nprintf '%s' \"$out\"") == shard_file(p, tasks - 1));
    CHECK(shell("bash -n <<'EOS'\n" + script + "EOS\necho parsed") == "parsed\n");
    CHECK(shell("bash -n <<'EOS'\n" + merge_script(p) + "EOS\necho parsed") == "parsed\n");
    CHECK(script.find("#SBATCH --array=" + array_ranges(shards) + "\n") != std::string::npos);
    CHECK(script.find("#SBATCH --cpus-per-task=4\n") != std::string::npos);
    CHECK(script.find("#SBATCH --partition=compute\n") != std::string::npos);
    CHECK(script.find("--set 'campaign.name=a b'") != std::string::npos);
  }
  CHECK(shard_file(plan(5000, 1000), 7) == "/scratch/out dir/shard-007-of-1000.h5");
  CHECK(shard_file(plan(5000, 1), 0) == "/scratch/out dir/shard-0-of-1.h5");
}
