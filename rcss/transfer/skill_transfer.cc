#include "rcss/transfer/skill_transfer.h"

#include "rcss/server.h"
#include "rcss/session.h"
#include "rcss/transfer/move_transfer.h"

namespace stormer::rcss {

ServerSkillBenchReport RunSkillBenchmarkOnServer(const std::vector<const skills::SkillDef*>& defs,
                                                 skills::SkillBenchSettings settings,
                                                 const ServerBenchSettings& server) {
  if (settings.presets.size() != 1) {
    throw ServerError("the server runs one physics: name one preset (e.g. --presets v19)");
  }
  const std::string& preset = settings.presets.front();
  const sim::Params preset_params = sim::LoadPreset(preset);
  ServerOptions options;
  options.binary = server.binary;
  options.noise = server.noise;
  ServerProcess process = ServerProcess::Start(options);
  Session session(&process);
  session.AddPlayer(sim::Side::kLeft, false);
  session.AddPlayer(sim::Side::kRight, false);
  CheckServerPhysics(preset_params, preset, process, session);
  session.Start();
  session.Idle();  // the libsim rows come first: the server runs on meanwhile

  ServerMoveEngine engine(&session);
  skills::EngineBench bench;
  bench.engine = &engine;
  bench.name = "rcssserver";
  bench.agree = !server.noise;
  bench.progress = server.progress;
  bench.stop = server.stop;
  settings.physics = session.params();
  settings.engine = &bench;

  ServerSkillBenchReport report;
  for (const skills::SkillDef* def : defs) {
    if (bench.Stopped()) break;
    report.skills.push_back(skills::RunSkillBenchmark(*def, settings));
  }
  report.stopped = bench.Stopped();
  process.CheckAlive();
  return report;
}

}  // namespace stormer::rcss
