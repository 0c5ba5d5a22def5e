/// footprint report RESULTS.h5 --out DIR [--analysis ANALYSIS.h5]: the analyst's HTML page.
///
/// 1. Flies the thesis's Delta II case (configs/delta2-thesis.yaml) into DIR/thesis.h5, the
///    launch file of `footprint simulate` plus /element_mass: the mass properties of every
///    separable element at each sample (for the thesis's Figs. 4-1 and 4-5..4-9).
/// 2. Without --analysis, runs `footprint analyze RESULTS.h5 --out DIR/analysis.h5` (this very
///    executable) when the command exists; the page degrades to the results file otherwise.
/// 3. Runs /usr/bin/python3 tools/report/make_report.py, found in the source tree
///    (FOOTPRINT_SOURCE_DIR at build time; FOOTPRINT_REPORT_SCRIPT and FOOTPRINT_PYTHON override).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cerrno>
#include <variant>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "config/launch_config.hpp"
#include "mass/assembly.hpp"
#include "output/analysis_file.hpp"
#include "output/campaign_results_reader.hpp"
#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"
#include "output/vehicle_file.hpp"
#include "output/version.hpp"
#include "vehicle/launch_setup.hpp"

#ifndef FOOTPRINT_SOURCE_DIR
#define FOOTPRINT_SOURCE_DIR "."
#endif

extern char** environ;

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace fp::cli {
namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

/// Runs argv[0] with argv (no shell); returns its exit status (128 + signal if killed).
int run_process(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> c;
  for (const auto& a : argv) c.push_back(const_cast<char*>(a.c_str()));
  c.push_back(nullptr);
  std::fflush(stdout);  // our lines before the child's
  std::fflush(stderr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, c[0], &actions, nullptr, c.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for " + argv[0] + " failed");
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

/// /element_mass in the launch file: for each separable element, its mass, CM (B, from the
/// nose tip), inertia about its own CM and about the vehicle's instantaneous CM, and whether it
/// is attached, at every history sample; zero mass and NaN properties once it is gone.
void write_element_mass(const std::string& path, const vehicle::VehicleModel& model,
                        const vehicle::VehicleRunResult& run) {
  std::map<std::string, double> jettisoned;
  for (const auto& e : run.timeline)
    if (e.name.rfind("jettison ", 0) == 0) jettisoned.emplace(e.name.substr(9), e.t);
  const std::size_t n = run.history.size(), ne = model.elements.size();
  struct Columns {
    std::vector<double> mass, cm, own, about, attached;
  };
  std::vector<Columns> cols(ne);
  std::vector<mass::Assembly> parts(ne);
  for (std::size_t k = 0; k < ne; ++k)
    for (std::size_t idx : model.elements[k].components) {
      mass::Component c = model.stack.component(idx);
      c.attached = true;
      parts[k].add(std::move(c));
    }
  std::vector<double> time;
  const double nan = std::nan("");
  std::vector<mass::PropellantState> tanks(std::max<std::size_t>(model.stack.tank_count(), 1));
  for (const auto& s : run.history) {
    time.push_back(s.t);
    for (std::size_t i = 0; i < tanks.size() && i < static_cast<std::size_t>(vehicle::kMaxTanks); ++i)
      tanks[i] = {s.x[vehicle::kPropellant + static_cast<int>(i)], 0.0, 0.0};
    std::vector<mass::MassState> st(ne);
    std::vector<bool> ok(ne, false);
    for (std::size_t k = 0; k < ne; ++k) {
      try {
        st[k] = parts[k].evaluate(tanks);
        ok[k] = true;
      } catch (const std::exception&) {
      }
    }
    // Attached before the jettison; at a sample exactly at the jettison time, whichever way
    // makes the elements add up to the vehicle's mass (samples there are taken before or after).
    const auto attached_sum = [&](bool at_event) {
      double m = 0;
      for (std::size_t k = 0; k < ne; ++k) {
        const auto it = jettisoned.find(model.elements[k].name);
        const bool on = it == jettisoned.end() || s.t < it->second || (at_event && s.t == it->second);
        if (on && ok[k]) m += st[k].mass;
      }
      return m;
    };
    const double total = s.diagnostics.mass.mass;
    const bool at_event = std::abs(attached_sum(true) - total) <= std::abs(attached_sum(false) - total);
    const Eigen::Vector3d cmv = s.diagnostics.mass.cm;
    for (std::size_t k = 0; k < ne; ++k) {
      const auto it = jettisoned.find(model.elements[k].name);
      const bool on = ok[k] && (it == jettisoned.end() || s.t < it->second || (at_event && s.t == it->second));
      Columns& c = cols[k];
      c.attached.push_back(on ? 1.0 : 0.0);
      c.mass.push_back(on ? st[k].mass : 0.0);
      const Eigen::Matrix3d about = st[k].inertia + mass::point_mass_inertia(st[k].mass, st[k].cm - cmv);
      for (int i = 0; i < 3; ++i) c.cm.push_back(on ? st[k].cm[i] : nan);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          c.own.push_back(on ? st[k].inertia(i, j) : nan);
          c.about.push_back(on ? about(i, j) : nan);
        }
    }
  }
  output::quiet_hdf5();
  H5::H5File f(path, H5F_ACC_RDWR);
  H5::Group g = f.createGroup("element_mass");
  output::write_attribute(g, "description",
                          "mass properties of each separable element (thesis Figs. 4-1, 4-6..4-9), written by "
                          "footprint report; B axes, positions from the nose tip (x = -station)");
  output::write_matrix(g, "time", time, n, 1, "s", "time from liftoff (the /vehicle samples)");
  for (std::size_t k = 0; k < ne; ++k) {
    H5::Group e = g.createGroup(model.elements[k].name);
    const Columns& c = cols[k];
    output::write_matrix(e, "attached", c.attached, n, 1, "1", "1 while the element is part of the vehicle");
    output::write_matrix(e, "mass", c.mass, n, 1, "kg", "element mass (0 once jettisoned)");
    output::write_matrix(e, "cm", c.cm, n, 3, "m", "element CM in B from the nose tip");
    output::write_matrix(e, "inertia", c.own, n, 9, "kg m^2", "inertia about the element's own CM, B axes, row-major");
    output::write_matrix(e, "inertia_about_vehicle_cm", c.about, n, 9, "kg m^2",
                         "inertia about the vehicle's instantaneous CM (parallel axes), B axes, row-major");
  }
}

/// Flies the thesis case into `path` (the `footprint simulate` code path) plus /element_mass.
void fly_thesis(const std::string& config, const std::string& path) {
  config::Document doc;
  const config::AnySpec any = config::load_any(config, {}, &doc);
  const auto* launch = std::get_if<vehicle::LaunchSpec>(&any);
  if (!launch) throw std::runtime_error(config + ": not a launch config");
  const vehicle::PreparedLaunch pl = vehicle::prepare_launch(*launch);
  const vehicle::VehicleRunResult run =
      vehicle::fly_vehicle(pl.environment, pl.vehicle, pl.pad, pl.flight, pl.altitude_breakpoints);
  output::write_launch(path, *pl.environment, run, launch->mission.name, doc.text, "");
  write_element_mass(path, *pl.vehicle, run);
}

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace

int report(const std::vector<std::string>& args) {
  std::string results, out, analysis, analysis_config, thesis_config, title;
  std::vector<std::string> links;
  bool no_analysis = false, no_thesis = false;
  const std::string src = FOOTPRINT_SOURCE_DIR;
  po::options_description opts(
      "usage: footprint report RESULTS.h5 --out DIR [--analysis ANALYSIS.h5] [--link LINK.h5 ...]\n"
      "Writes DIR/index.html, one self-contained page for the safety analyst: footprint maps,\n"
      "impact ranges, the nominal trajectory, attitude of selected runs, the thesis's mass-property\n"
      "plots, the tables per failure mode and window, and the campaign's specification.\n\noptions");
  opts.add_options()("help,h", "show this help")("out,o", po::value<std::string>(&out), "output directory")(
      "analysis", po::value<std::string>(&analysis),
      "ANALYSIS.h5 from footprint analyze (default: run footprint analyze into DIR/analysis.h5 if it exists)")(
      "analysis-config", po::value<std::string>(&analysis_config), "--config passed to footprint analyze")(
      "no-analysis", po::bool_switch(&no_analysis), "report the results file alone")(
      "thesis-config", po::value<std::string>(&thesis_config)->default_value(src + "/configs/delta2-thesis.yaml"),
      "launch config flown for the thesis's mass-property plots")(
      "no-thesis", po::bool_switch(&no_thesis), "leave out the thesis's mass-property plots")(
      "title", po::value<std::string>(&title), "page title (default: the campaign name)")(
      "link", po::value<std::vector<std::string>>(&links)->composing(),
      "LINK.h5 of footprint link, for the section on the FTS command link (repeatable)");
  const auto vm = parse_command(args, opts, {{"results", po::value<std::string>(&results)}},
                              "environment: FOOTPRINT_PYTHON (default /usr/bin/python3), FOOTPRINT_REPORT_SCRIPT (default\n  " +
                                  src + "/tools/report/make_report.py)\n");
  if (!vm) return 0;
  if (results.empty()) throw std::runtime_error("missing RESULTS.h5 (see footprint report --help)");
  if (out.empty()) throw std::runtime_error("missing --out DIR");
  if (!fs::is_regular_file(results)) throw std::runtime_error("cannot open " + results);
  if (!analysis.empty() && !fs::is_regular_file(analysis)) throw std::runtime_error("cannot open " + analysis);
  // A config the user names is used or refused; only an option left out falls back.
  const bool thesis_named = !vm->at("thesis-config").defaulted();
  if (!analysis_config.empty() && !fs::is_regular_file(analysis_config))
    throw std::runtime_error("--analysis-config " + analysis_config + ": cannot open it");
  if (thesis_named && !no_thesis && !fs::is_regular_file(thesis_config))
    throw std::runtime_error("--thesis-config " + thesis_config + ": cannot open it");
  for (const std::string& l : links)
    if (!fs::is_regular_file(l)) throw std::runtime_error("cannot open " + l);
  // Both inputs are read through the project's readers first, which check every table's shape
  // and name the file and what is missing; the page is never made of a file they refuse.
  output::read_campaign_results(results);
  if (!analysis.empty()) output::read_analysis(analysis);
  fs::create_directories(out);
  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  std::string thesis;
  if (!no_thesis) {
    thesis = (fs::path(out) / "thesis.h5").string();
    try {
      fly_thesis(thesis_config, thesis);
      std::printf("flew the thesis case %s into %s (%.1f s)\n", thesis_config.c_str(), thesis.c_str(), seconds());
    } catch (const std::exception& e) {
      if (thesis_named) throw std::runtime_error("--thesis-config " + thesis_config + ": " + e.what());
      std::fprintf(stderr, "footprint report: warning: no thesis plots (%s)\n", e.what());
      thesis.clear();
    } catch (const H5::Exception& e) {
      if (thesis_named) throw std::runtime_error("--thesis-config " + thesis_config + ": " + thesis + ": " + e.getDetailMsg());
      std::fprintf(stderr, "footprint report: warning: no thesis plots (%s: %s)\n", thesis.c_str(), e.getDetailMsg().c_str());
      thesis.clear();
    }
  }

  if (analysis.empty() && !no_analysis) {
    const std::string self = self_executable();
    const std::string target = (fs::path(out) / "analysis.h5").string();
    if (!self.empty() && run_process({self, "analyze", "--help"}, true) == 0) {
      std::vector<std::string> cmd{self, "analyze", results, "--out", target};
      if (!analysis_config.empty()) cmd.insert(cmd.end(), {"--config", analysis_config});
      const int rc = run_process(cmd, false);
      if (rc == 0 && fs::is_regular_file(target)) {
        analysis = target;
        std::printf("analysed %s into %s (%.1f s)\n", results.c_str(), target.c_str(), seconds());
      } else if (!analysis_config.empty()) {
        throw std::runtime_error("footprint analyze failed with --analysis-config " + analysis_config + " (exit " +
                                 std::to_string(rc) + ")");
      } else {
        std::fprintf(stderr, "footprint report: warning: footprint analyze failed (exit %d); results-only report\n", rc);
      }
    } else {
      std::printf("no footprint analyze command: results-only report\n");
    }
  }

  const std::string python = env_or("FOOTPRINT_PYTHON", "/usr/bin/python3");
  const std::string script = env_or("FOOTPRINT_REPORT_SCRIPT", src + "/tools/report/make_report.py");
  if (!fs::is_regular_file(script))
    throw std::runtime_error("report script " + script + " not found (set FOOTPRINT_REPORT_SCRIPT)");
  std::vector<std::string> cmd{python, "-B", script, results, "--out", out, "--software-version", output::kVersion};
  if (!analysis.empty()) cmd.insert(cmd.end(), {"--analysis", analysis});
  if (!thesis.empty()) cmd.insert(cmd.end(), {"--thesis", thesis});
  if (!title.empty()) cmd.insert(cmd.end(), {"--title", title});
  for (const std::string& l : links) cmd.insert(cmd.end(), {"--link", l});
  const int rc = run_process(cmd, false);
  if (rc != 0) throw std::runtime_error(script + " failed (exit " + std::to_string(rc) + ")");
  std::printf("wrote %s (%.1f s)\n", (fs::path(out) / "index.html").string().c_str(), seconds());
  return 0;
}

}  // namespace fp::cli
