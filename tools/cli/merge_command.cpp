// footprint merge: joins the results files of a campaign's shards (output::merge_campaigns).
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "cli/safe_output.hpp"
#include "cli/commands.hpp"
#include "output/campaign_merge.hpp"

namespace fp::cli {

int merge(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: footprint merge OUT.h5 SHARD.h5 ...\n"
                 "Joins the results files of the shards of one campaign (footprint run --shard k/N) into one,\n"
                 "as if it had run unsharded; refuses files from different campaigns or with a run twice.\n";
    return args.empty() ? 2 : 0;
  }
  if (args.size() < 2) throw std::runtime_error("expected OUT.h5 and at least one SHARD.h5");
  for (const std::string& a : args)
    if (!a.empty() && a[0] == '-') throw std::runtime_error("merge: unknown option '" + a + "' (see footprint merge --help)");
  SafeOutput file(args[0], {args.begin() + 1, args.end()});
  const output::MergeSummary s = output::merge_campaigns(file.temporary(), {args.begin() + 1, args.end()});
  file.commit();
  for (const std::string& note : s.notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  std::printf("%s: %zu runs, %zu impacts from %zu files (%zu confirmed run by run against their journals)\n",
              args[0].c_str(), s.runs, s.impacts, args.size() - 1, s.journals_confirmed);
  return 0;
}

}  // namespace fp::cli
