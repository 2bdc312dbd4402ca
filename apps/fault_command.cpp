// `liosam inject-fault`: copies a bag with one named fault injected (see liosam/faults/fault.hpp).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "liosam/faults/bag_rewrite.hpp"
#include "liosam/faults/fault.hpp"

namespace liosam::apps {
namespace {

struct FaultArgs {
  std::string bag, out, fault;
};

std::string faultHelp() {
  std::string help = "NAME[:key=value,...]; times are s after the bag's first message. Faults:";
  for (const faults::FaultType& type : faults::faultTypes()) help += "\n  " + type.name + "  " + type.usage;
  return help;
}

}  // namespace

void addFaultCommand(CLI::App& app) {
  auto args = std::make_shared<FaultArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inject-fault", "Copy a bag with one fault injected (IMU gaps, dropped scans, GPS jumps...)");
  cmd->add_option("--bag", args->bag, "input bag")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output bag (overwritten)")->required();
  cmd->add_option("--fault", args->fault, faultHelp())->required();
  cmd->callback([args] {
    guarded([&] {
      const faults::RewriteCounts c = faults::injectFault(args->bag, args->out, args->fault);
      std::printf("%s: %zu messages read, %zu written, %zu affected by %s\n", args->out.c_str(),
                  c.read, c.written, c.affected, args->fault.c_str());
    });
  });
}

}  // namespace liosam::apps
