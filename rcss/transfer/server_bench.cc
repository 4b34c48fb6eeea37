#include "rcss/transfer/server_bench.h"

#include <vector>

namespace stormer::rcss {

void CheckServerPhysics(const sim::Params& preset, const std::string& preset_name,
                        const ServerProcess& process, const Session& session) {
  const std::vector<std::string> differences =
      sim::ParamDifferences(WithServerArguments(preset, process.arguments()), session.params());
  if (!differences.empty()) {
    throw ServerError("the rcssserver at " + process.binary() + " does not run preset " +
                      preset_name + "'s physics: " + std::to_string(differences.size()) +
                      " parameters differ (first: " + differences.front() + ", preset / server)");
  }
}

}  // namespace stormer::rcss
