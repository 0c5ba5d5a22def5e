#pragma once
/// Command-line parsing shared by the subcommands: named options plus positional arguments.
#include <boost/program_options.hpp>

#include <initializer_list>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace fp::cli {

struct Positional {
  const char* name;
  boost::program_options::value_semantic* value;  ///< e.g. po::value<std::string>(&path)
};

/// Parses `args`; prints `opts` (and `help_extra`) and returns nullopt for --help.
inline std::optional<boost::program_options::variables_map> parse_command(
    const std::vector<std::string>& args, const boost::program_options::options_description& opts,
    std::initializer_list<Positional> positional, const std::string& help_extra = "") {
  namespace po = boost::program_options;
  po::options_description hidden;
  po::positional_options_description pos;
  for (const Positional& p : positional) {
    hidden.add_options()(p.name, p.value);
    pos.add(p.name, 1);
  }
  po::options_description all;
  all.add(opts).add(hidden);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << opts << "\n" << help_extra;
    return std::nullopt;
  }
  return vm;
}

}  // namespace fp::cli
