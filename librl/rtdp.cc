// Non-template parts of RTDP (see rtdp.h): the settings fingerprint.
#include "librl/rtdp.h"

namespace stormer::rl {

uint64_t SettingsHash(const RtdpSettings& settings) {
  ByteWriter out;
  out.String("rtdp-settings-v1");
  out.U64(settings.seed);
  out.U32(static_cast<uint32_t>(settings.trials_per_cycle));
  out.U32(static_cast<uint32_t>(settings.max_steps));
  out.F64(settings.epsilon);
  out.U8(static_cast<uint8_t>(settings.update));
  WriteSettings(settings.backprop, &out);
  WriteSettings(settings.rprop, &out);
  out.U32(static_cast<uint32_t>(settings.rprop_epochs));
  out.U8(settings.reset_rprop_each_cycle ? 1 : 0);
  out.F64(settings.target_max);
  WriteSettings(settings.lookahead, &out);
  out.U32(static_cast<uint32_t>(settings.pretrain_epochs));
  out.U32(static_cast<uint32_t>(settings.pretrain_states));
  out.F64(settings.pretrain_target);
  // Appended only when set, so that checkpoints of runs without it keep their fingerprint.
  if (settings.timeout_target >= 0.0) out.F64(settings.timeout_target);
  return Fnv1a64(out.bytes());
}

}  // namespace stormer::rl
