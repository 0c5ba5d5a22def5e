/// footprint: the command-line tool. Subcommands: simulate, validate, gravity, run, replay, merge, allocate, analyze, export, report.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace {

void usage(std::ostream& o) {
  o << "footprint: 6-DOF launch-vehicle and debris trajectories for range safety\n\n"
       "usage: footprint COMMAND [options]\n\n"
       "commands:\n"
       "  simulate CONFIG [--out FILE.h5] [--set key.path=value ...]  fly one trajectory\n"
       "  validate CONFIG [--set key.path=value ...]                  check a config\n"
       "  gravity --model builtin|PATH --degree N [--order M]         gravity at ECEF points\n"
       "  run CAMPAIGN.yaml --out RESULTS.h5 [--runs N] [--threads N] [--shard k/N] [--resume]\n"
       "                                                              a Monte Carlo campaign\n"
       "  replay RESULTS.h5 RUN_ID --out RUN.h5                       re-fly one run, full history\n"
       "  merge OUT.h5 SHARD.h5 ...                                   join the shards of a campaign\n"
       "  allocate CAMPAIGN.yaml --pilot ANALYSIS.h5 [--runs N]     Neyman allocation from a pilot\n"
       "  analyze RESULTS.h5 [--config ANALYSIS.yaml] --out ANALYSIS.h5\n"
       "                                                              footprints, Ec, risk, IIP crossings\n"
       "  export ANALYSIS.h5 [--kml F] [--geojson F] [--csv F]        map layers for GIS tools\n"
       "  report RESULTS.h5 --out DIR [--analysis ANALYSIS.h5]       the analyst's HTML report\n\n"
       "`footprint COMMAND --help` describes each command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string cmd = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      usage(std::cout);
      return 0;
    }
    if (cmd == "simulate") return fp::cli::simulate(args);
    if (cmd == "validate") return fp::cli::validate(args);
    if (cmd == "gravity") return fp::cli::gravity(args);
    if (cmd == "run") return fp::cli::run(args);
    if (cmd == "replay") return fp::cli::replay(args);
    if (cmd == "merge") return fp::cli::merge(args);
    if (cmd == "allocate") return fp::cli::allocate(args);
    if (cmd == "analyze") return fp::cli::analyze(args);
    if (cmd == "export") return fp::cli::export_files(args);
    if (cmd == "report") return fp::cli::report(args);
    std::cerr << "footprint: unknown command '" << cmd << "'\n\n";
    usage(std::cerr);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "footprint " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
}
