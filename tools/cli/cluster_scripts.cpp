#include "cli/cluster_scripts.hpp"

#include <cstdio>
#include <sstream>

namespace fp::cli {
namespace {

int digits(std::uint64_t n) {
  int d = 1;
  while (n >= 10) n /= 10, ++d;
  return d;
}

/// The #SBATCH lines both jobs share: where they run and what they may use.
void resources(std::ostringstream& s, const ClusterPlan& p) {
  if (!p.partition.empty()) s << "#SBATCH --partition=" << p.partition << "\n";
  if (!p.time.empty()) s << "#SBATCH --time=" << p.time << "\n";
  if (!p.account.empty()) s << "#SBATCH --account=" << p.account << "\n";
  if (!p.qos.empty()) s << "#SBATCH --qos=" << p.qos << "\n";
}

}  // namespace

std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shard_file(const ClusterPlan& plan, std::uint64_t shard) {
  char b[64];
  std::snprintf(b, sizeof b, "shard-%0*llu-of-%llu.h5", digits(plan.tasks - 1), static_cast<unsigned long long>(shard),
                static_cast<unsigned long long>(plan.tasks));
  return plan.dir + "/" + b;
}

std::uint64_t shard_runs(std::uint64_t runs, std::uint64_t tasks, std::uint64_t shard) {
  return shard < runs ? (runs - 1 - shard) / tasks + 1 : 0;
}

std::string array_ranges(const std::vector<std::uint64_t>& shards) {
  std::string out;
  for (std::size_t i = 0; i < shards.size();) {
    std::size_t j = i;
    while (j + 1 < shards.size() && shards[j + 1] == shards[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(shards[i]);
    if (j > i) out += "-" + std::to_string(shards[j]);
    i = j + 1;
  }
  return out;
}

std::string task_script(const ClusterPlan& p, const std::vector<std::uint64_t>& shards) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Footprint campaign " << p.name << ": " << p.runs << " runs in " << p.tasks << " shards, one Slurm array task each\n"
    << "# (written by footprint cluster submit; README \"Campaigns on a Slurm cluster\").\n"
    << "#SBATCH --job-name=fp-" << p.name << "\n"
    << "#SBATCH --array=" << array_ranges(shards) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << p.cpus << "\n";
  if (!p.mem.empty()) s << "#SBATCH --mem=" << p.mem << "\n";
  resources(s, p);
  s << "#SBATCH --requeue\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --output=" << p.dir << "/slurm/logs/task-%a.out\n";
  for (const std::string& o : p.sbatch_options) s << "#SBATCH " << o << "\n";
  s << "set -euo pipefail\n"
    << "# Task k flies the runs whose id % " << p.tasks << " == k on the cores Slurm gave it, and its journal\n"
    << "# keeps every finished run: a task cancelled, requeued or preempted continues where it\n"
    << "# stopped (--resume), never flying a run twice into the results; Slurm's SIGTERM at the time\n"
    << "# limit lets it finish the runs in flight and write its file.\n"
    << "shard=$SLURM_ARRAY_TASK_ID\n"
    << "out=" << shell_quote(p.dir) << "/$(printf 'shard-%0" << digits(p.tasks - 1) << "d-of-" << p.tasks << ".h5' \"$shard\")\n"
    << "exec " << shell_quote(p.footprint) << " run " << shell_quote(p.campaign) << " --out \"$out\" --shard \"$shard/" << p.tasks
    << "\" \\\n  --runs " << p.runs << " --resume --quiet --threads \"${SLURM_CPUS_PER_TASK:-1}\"";
  for (const std::string& set : p.sets) s << " --set " << shell_quote(set);
  s << "\n";
  return s.str();
}

std::string merge_script(const ClusterPlan& p) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Footprint campaign " << p.name << ": joins its " << p.tasks << " shards into results.h5 once every array\n"
    << "# task has succeeded (submitted with --dependency=afterok on the array; a failed or cancelled\n"
    << "# task cancels this job: re-submit, and only what is missing runs again).\n"
    << "#SBATCH --job-name=fp-" << p.name << "-merge\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --kill-on-invalid-dep=yes\n";
  resources(s, p);
  s << "#SBATCH --open-mode=append\n"
    << "#SBATCH --output=" << p.dir << "/slurm/logs/merge.out\n";
  for (const std::string& o : p.sbatch_options) s << "#SBATCH " << o << "\n";
  s << "set -euo pipefail\n"
    << "# The merge streams (bounded memory for any number of shards and runs) and refuses a shard\n"
    << "# missing or of another campaign; results.h5 appears only when complete.\n"
    << "exec " << shell_quote(p.footprint) << " merge " << shell_quote(p.dir + "/results.h5") << " " << shell_quote(p.dir) << "/shard-*-of-"
    << p.tasks << ".h5\n";
  return s.str();
}

}  // namespace fp::cli
