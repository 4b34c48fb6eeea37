// Non-template parts of fitted value iteration (see fitted_value_iteration.h): the settings
// fingerprint.
#include "librl/fitted_value_iteration.h"

namespace stormer::rl {

uint64_t SettingsHash(const FviSettings& settings) {
  ByteWriter out;
  out.String("fvi-settings-v1");
  out.U64(settings.seed);
  out.U32(static_cast<uint32_t>(settings.num_states));
  out.U8(settings.resample_each_loop ? 1 : 0);
  out.U8(settings.include_terminal_states ? 1 : 0);
  out.U32(static_cast<uint32_t>(settings.epochs));
  WriteSettings(settings.rprop, &out);
  out.U8(settings.reinit_each_loop ? 1 : 0);
  out.F64(settings.init_range);
  out.U8(settings.horizon_cap ? 1 : 0);
  out.F64(settings.target_max);
  WriteSettings(settings.lookahead, &out);
  return Fnv1a64(out.bytes());
}

}  // namespace stormer::rl
