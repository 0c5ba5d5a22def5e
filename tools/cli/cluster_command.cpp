// footprint cluster submit / status: a campaign on a Slurm cluster (cluster_scripts.hpp).
#include <H5Cpp.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/campaign_setup.hpp"
#include "cli/cluster_scripts.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/subprocess.hpp"
#include "config/campaign_config.hpp"
#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"
#include "scenarios/journal.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace fp::cli {
namespace {

const char* const kUsage =
    "usage: footprint cluster submit CAMPAIGN.yaml --out DIR --tasks N [options]\n"
    "       footprint cluster status DIR\n"
    "Runs a campaign on a Slurm cluster: a job array of N tasks, task k flying shard k/N\n"
    "(footprint run --shard k/N --resume into DIR/shard-K-of-N.h5), and a merge job that\n"
    "starts when every task has succeeded and writes DIR/results.h5. Submitting again with the\n"
    "same arguments flies only what is missing (a cancelled, failed or timed-out task continues\n"
    "from its journal). status shows the runs done per shard.\n";

/// The shards' progress, from their journals and results files.
struct ShardState {
  std::uint64_t expected = 0, journaled = 0;
  bool file_complete = false;  ///< the results file holds every run of the shard
  std::string problem;         ///< a journal or file that cannot be read
  bool complete() const { return file_complete && journaled == expected && problem.empty(); }
};

ShardState shard_state(const ClusterPlan& plan, std::uint64_t k) {
  ShardState s;
  s.expected = shard_runs(plan.runs, plan.tasks, k);
  const std::string file = shard_file(plan, k), journal = file + ".journal";
  try {
    if (fs::exists(journal))
      s.journaled = scenarios::index_journal(journal, {plan.runs, k, plan.tasks}).records.size();
  } catch (const std::exception& e) {
    s.problem = e.what();
  }
  if (fs::exists(file)) {
    try {
      output::quiet_hdf5();
      const H5::H5File f(file, H5F_ACC_RDONLY);
      s.file_complete = output::read_number_attribute(f.openGroup("/"), "runs_done") == static_cast<double>(s.expected);
    } catch (const H5::Exception& e) {
      s.problem = file + ": " + e.getDetailMsg();
    }
  }
  return s;
}

/// DIR/slurm/campaign.txt: what the directory holds, compared on every submission.
std::string identity(const ClusterPlan& p) {
  std::ostringstream s;
  s << "# footprint cluster submit: the campaign of this directory (a submission with other values is refused)\n"
    << "campaign=" << p.campaign << "\nruns=" << p.runs << "\ntasks=" << p.tasks << "\n";
  for (const auto& set : p.sets) s << "set=" << set << "\n";
  return s.str();
}

/// The values of `key` in the key=value lines of an identity() text, joined by ", " ("" if none).
std::string identity_value(const std::string& text, const std::string& key) {
  std::istringstream s(text);
  std::string line, all;
  while (std::getline(s, line))
    if (line.rfind(key + "=", 0) == 0) all += (all.empty() ? "" : ", ") + line.substr(key.size() + 1);
  return all;
}

void check_identity(const ClusterPlan& p) {
  const std::string path = p.dir + "/slurm/campaign.txt";
  const std::string mine = identity(p);
  if (!fs::exists(path)) {
    std::ofstream(path) << mine;
    return;
  }
  std::ifstream in(path);
  const std::string theirs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (theirs == mine) return;
  auto shown = [](const std::string& v) { return v.empty() ? std::string("(none)") : v; };
  for (const char* key : {"campaign", "runs", "tasks", "set"})
    if (identity_value(theirs, key) != identity_value(mine, key))
      throw std::runtime_error(p.dir + " holds another campaign split: its " + key + " is " + shown(identity_value(theirs, key)) +
                               ", this submission's " + shown(identity_value(mine, key)) + " (" + path +
                               "); submit with the same values, or into a new --out");
}

/// An output directory as the scripts name it: absolute, normal, without a trailing slash.
std::string absolute_dir(const std::string& path) {
  std::string dir = fs::absolute(path).lexically_normal().string();
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

/// Slurm's state of the jobs of the last submission ("12_3 RUNNING" lines), empty if none is
/// queued or running any more (or Slurm is not reachable from here).
std::string active_jobs(const std::string& dir) {
  std::ifstream in(dir + "/slurm/jobs.txt");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') last = line;
  if (last.empty() || !on_path("squeue")) return "";
  std::istringstream s(last);
  std::string ids, id;
  while (s >> id) ids += (ids.empty() ? "" : ",") + id;
  const ProgramResult r = run_program({"squeue", "-h", "-o", "%i %T %r", "-j", ids});
  return r.status == 0 ? r.output : "";
}

/// sbatch --parsable's job id, or an error with what sbatch said.
std::string submit(const std::vector<std::string>& argv, const std::string& what) {
  const ProgramResult r = run_program(argv);
  if (!r.found) throw std::runtime_error("no Slurm here: sbatch is not on PATH (use --dry-run to write the scripts only)");
  std::string out = r.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  const std::string last = out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1);
  const std::string id = last.substr(0, last.find(';'));
  if (r.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch refused the " + what + " (exit " + std::to_string(r.status) + "): " + out);
  return id;
}

std::string self_path() {
  char b[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", b, sizeof b - 1);
  if (n <= 0) throw std::runtime_error("cannot find this program's path (/proc/self/exe)");
  return std::string(b, static_cast<std::size_t>(n));
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f.flush()) throw std::runtime_error(path + ": cannot write");
}

int submit_command(const std::vector<std::string>& args) {
  ClusterPlan p;
  std::string campaign, out;
  long tasks = 0, runs = -1, cpus = 1;
  po::options_description opts(std::string(kUsage) + "\nsubmit options");
  opts.add_options()("help,h", "show this help")("out,o", po::value<std::string>(&out), "output directory")(
      "tasks", po::value<long>(&tasks), "array tasks, one shard each (at most the runs)")(
      "runs", po::value<long>(&runs), "number of runs (overrides campaign.runs)")(
      "cpus", po::value<long>(&cpus)->default_value(1), "cores per task (its TBB threads)")(
      "partition", po::value<std::string>(&p.partition), "Slurm partition (default: the cluster's)")(
      "time", po::value<std::string>(&p.time), "time limit per task, Slurm's format (e.g. 2:00:00)")(
      "mem", po::value<std::string>(&p.mem), "memory per task, Slurm's format (e.g. 2G)")(
      "account", po::value<std::string>(&p.account), "Slurm account")("qos", po::value<std::string>(&p.qos), "Slurm QOS")(
      "sbatch-option", po::value<std::vector<std::string>>(&p.sbatch_options)->composing(),
      "another #SBATCH line for both jobs, e.g. --sbatch-option=--constraint=avx2 (repeatable)")(
      "set", po::value<std::vector<std::string>>(&p.sets)->composing(), "override a campaign value: key.path=value")(
      "dry-run", "write and print the scripts, submit nothing");
  const auto vm = parse_command(args, opts, {{"campaign", po::value<std::string>(&campaign)}});
  if (!vm) return 0;
  if (campaign.empty()) throw std::runtime_error("missing CAMPAIGN (see footprint cluster --help)");
  if (out.empty()) throw std::runtime_error("--out DIR is required");
  if (!vm->count("tasks")) throw std::runtime_error("--tasks N is required");
  const bool dry = vm->count("dry-run") > 0;

  config::Document doc;
  config::CampaignSpec spec = config::load_campaign(campaign, p.sets, &doc);
  if (vm->count("runs")) {
    if (runs < 1 || runs > 100'000'000) throw std::runtime_error("--runs expects 1 to 100000000, got " + std::to_string(runs));
    spec.runs = static_cast<std::uint64_t>(runs);
  }
  if (tasks < 1 || tasks > 1'000'000) throw std::runtime_error("--tasks expects 1 to 1000000, got " + std::to_string(tasks));
  if (static_cast<std::uint64_t>(tasks) > spec.runs)
    throw std::runtime_error("--tasks " + std::to_string(tasks) + " is more than the campaign's " + std::to_string(spec.runs) +
                             " runs: a task would have no run to fly");
  if (cpus < 1 || cpus > 1024) throw std::runtime_error("--cpus expects 1 to 1024, got " + std::to_string(cpus));
  for (const std::string& o : p.sbatch_options)
    if (o.rfind("--", 0) != 0 || o.find('\n') != std::string::npos)
      throw std::runtime_error("--sbatch-option expects one sbatch option such as --constraint=avx2, got '" + o + "'");
  for (const std::string* v : {&p.partition, &p.time, &p.mem, &p.account, &p.qos})
    if (v->find_first_of(" \t\n'\"") != std::string::npos) throw std::runtime_error("'" + *v + "' is not a Slurm value");
  (void)campaign_context(spec);  // refused here (e.g. too few runs for its strata), not in every task
  p.name = spec.name;
  p.footprint = self_path();
  p.campaign = fs::absolute(campaign).lexically_normal().string();
  p.dir = absolute_dir(out);
  p.runs = spec.runs;
  p.tasks = static_cast<std::uint64_t>(tasks);
  p.cpus = static_cast<unsigned>(cpus);
  if (fs::exists(p.dir) && !fs::is_directory(p.dir)) throw std::runtime_error(p.dir + " exists and is not a directory");
  fs::create_directories(p.dir + "/slurm/logs");
  check_identity(p);

  std::vector<std::uint64_t> todo;
  for (std::uint64_t k = 0; k < p.tasks; ++k)
    if (!shard_state(p, k).complete()) todo.push_back(k);
  const bool merged = fs::exists(p.dir + "/results.h5");
  if (todo.empty() && merged) {
    std::printf("%s: all %llu shards are done and merged in results.h5; nothing to submit\n", p.dir.c_str(),
                static_cast<unsigned long long>(p.tasks));
    return 0;
  }
  const std::string tasks_path = p.dir + "/slurm/tasks.sbatch", merge_path = p.dir + "/slurm/merge.sbatch";
  if (!todo.empty()) write_file(tasks_path, task_script(p, todo));
  write_file(merge_path, merge_script(p));
  if (dry) {
    if (!todo.empty()) std::printf("# %s\n%s\n", tasks_path.c_str(), task_script(p, todo).c_str());
    std::printf("# %s\n%s\n", merge_path.c_str(), merge_script(p).c_str());
    std::printf("# to submit:\n");
    if (!todo.empty()) std::printf("#   array=$(sbatch --parsable %s)\n", tasks_path.c_str());
    std::printf("#   sbatch --parsable %s%s\n", todo.empty() ? "" : "--dependency=afterok:$array ", merge_path.c_str());
    return 0;
  }
  if (!on_path("sbatch")) throw std::runtime_error("no Slurm here: sbatch is not on PATH (use --dry-run to write the scripts only)");
  if (!p.partition.empty()) {
    const ProgramResult r = run_program({"sinfo", "-h", "-o", "%R"});
    std::istringstream known(r.output);
    std::string name, names;
    bool found = false;
    while (known >> name) {
      found = found || name == p.partition;
      names += (names.empty() ? "" : ", ") + name;
    }
    if (r.status == 0 && !found)
      throw std::runtime_error("no partition '" + p.partition + "' on this cluster (sinfo lists: " + names + ")");
  }
  if (const std::string active = active_jobs(p.dir); !active.empty())
    throw std::runtime_error("the last submission into " + p.dir + " still has jobs queued or running:\n" + active +
                             "wait for them (footprint cluster status " + p.dir + ") or scancel them, then submit again");
  std::string array_id;
  if (!todo.empty()) array_id = submit({"sbatch", "--parsable", tasks_path}, "job array");
  std::vector<std::string> merge_args = {"sbatch", "--parsable"};
  if (!array_id.empty()) merge_args.push_back("--dependency=afterok:" + array_id);
  merge_args.push_back(merge_path);
  const std::string merge_id = submit(merge_args, "merge job");
  {
    std::ofstream jobs(p.dir + "/slurm/jobs.txt", std::ios::app);
    jobs << (array_id.empty() ? "" : array_id + " ") << merge_id << "\n";
  }
  if (!todo.empty())
    std::printf("submitted array job %s: %zu of %llu shards (tasks %s), %llu runs in all\n", array_id.c_str(), todo.size(),
                static_cast<unsigned long long>(p.tasks), array_ranges(todo).c_str(), static_cast<unsigned long long>(p.runs));
  std::printf("submitted merge job %s%s: writes %s/results.h5\n", merge_id.c_str(),
              array_id.empty() ? "" : (" (after every task of " + array_id + " succeeds)").c_str(), p.dir.c_str());
  std::printf("progress: footprint cluster status %s\n", p.dir.c_str());
  return 0;
}

int status_command(const std::vector<std::string>& args) {
  if (args.size() != 1 || args[0].empty() || args[0][0] == '-') {
    std::cout << "usage: footprint cluster status DIR\n";
    return args.size() == 1 && (args[0] == "--help" || args[0] == "-h") ? 0 : 2;
  }
  ClusterPlan p;
  p.dir = absolute_dir(args[0]);
  const std::string id_path = p.dir + "/slurm/campaign.txt";
  std::ifstream in(id_path);
  if (!in) throw std::runtime_error(id_path + " not found: " + args[0] + " is not a directory of footprint cluster submit");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto count = [&](const char* key) {
    const std::string v = identity_value(text, key);
    if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error(id_path + ": no whole number in its " + key + "= line");
    return std::stoull(v);
  };
  p.campaign = identity_value(text, "campaign");
  p.runs = count("runs");
  p.tasks = count("tasks");
  if (p.tasks == 0 || p.runs == 0) throw std::runtime_error(id_path + ": no runs= and tasks= lines");
  std::printf("%s: %llu runs in %llu shards\n", p.campaign.c_str(), static_cast<unsigned long long>(p.runs),
              static_cast<unsigned long long>(p.tasks));
  std::printf("%8s %10s %10s  %s\n", "shard", "runs done", "of", "results file");
  std::uint64_t done = 0, complete = 0;
  for (std::uint64_t k = 0; k < p.tasks; ++k) {
    const ShardState s = shard_state(p, k);
    done += s.journaled;
    complete += s.complete();
    std::printf("%8llu %10llu %10llu  %s\n", static_cast<unsigned long long>(k), static_cast<unsigned long long>(s.journaled),
                static_cast<unsigned long long>(s.expected),
                !s.problem.empty() ? ("unreadable: " + s.problem).c_str() : s.file_complete ? "written" : "-");
  }
  std::printf("%llu of %llu runs done (%.1f %%), %llu of %llu shards complete; merged results.h5: %s\n",
              static_cast<unsigned long long>(done), static_cast<unsigned long long>(p.runs), 100.0 * done / p.runs,
              static_cast<unsigned long long>(complete), static_cast<unsigned long long>(p.tasks),
              fs::exists(p.dir + "/results.h5") ? "written" : "not yet");
  const std::string active = active_jobs(p.dir);
  std::printf("%s", active.empty() ? "no job of the last submission is queued or running\n" : ("slurm:\n" + active).c_str());
  return 0;
}

}  // namespace

int cluster(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage << "\n`footprint cluster submit --help` lists the submit options.\n";
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "submit") return submit_command(rest);
  if (args[0] == "status") return status_command(rest);
  throw std::runtime_error("cluster: unknown action '" + args[0] + "' (submit or status)");
}

}  // namespace fp::cli
