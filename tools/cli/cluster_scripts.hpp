#pragma once
/// The Slurm batch scripts of `footprint cluster submit`: a job array whose task k flies shard
/// k/N of the campaign (footprint run --shard k/N --resume, TBB on the task's cores), and a
/// merge job that Slurm starts once every task has succeeded (afterok) and that writes
/// DIR/results.h5. Plain text from plain values; README "Campaigns on a Slurm cluster" shows
/// and explains them.
#include <cstdint>
#include <string>
#include <vector>

namespace fp::cli {

struct ClusterPlan {
  std::string name;            ///< the campaign's name (the jobs' names)
  std::string footprint;       ///< absolute path of this program
  std::string campaign;        ///< absolute path of the campaign file
  std::string dir;             ///< absolute output directory
  std::uint64_t runs = 0, tasks = 0;
  std::vector<std::string> sets;  ///< --set overrides of the campaign, passed to every task
  // Resources (empty: the cluster's defaults).
  std::string partition, time, mem, account, qos;
  unsigned cpus = 1;
  std::vector<std::string> sbatch_options;  ///< more #SBATCH lines, as given
};

/// DIR/shard-K-of-N.h5, K zero-padded to the digits of N - 1 (so the files sort in shard order).
std::string shard_file(const ClusterPlan& plan, std::uint64_t shard);
/// Runs of the campaign in shard k of N: ids below `runs` with id % N == k.
std::uint64_t shard_runs(std::uint64_t runs, std::uint64_t tasks, std::uint64_t shard);
/// "0-3,7,9-10" for Slurm's --array.
std::string array_ranges(const std::vector<std::uint64_t>& shards);
/// The job array's script for the given shards.
std::string task_script(const ClusterPlan& plan, const std::vector<std::uint64_t>& shards);
/// The merge job's script (its dependency on the array is given to sbatch at submission).
std::string merge_script(const ClusterPlan& plan);
/// A word quoted for the shell.
std::string shell_quote(const std::string& word);

}  // namespace fp::cli
