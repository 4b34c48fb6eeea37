// Fuzz target: rcssserver conf-file text through ApplyConf (libsim/params.h). A refused text
// must give one ParamsError line "fuzz.conf:LINE: ..."; an accepted one must give Params inside
// every parameter's valid range whose full listing (ParamsToConf) reads back to the same Params.
#include <string>

#include "libsim/params.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzConf(std::string_view data) {
  sim::Params params;
  try {
    sim::ApplyConf(data, "fuzz.conf", &params);
  } catch (const sim::ParamsError& e) {
    CheckOneLineError(e.what(), "fuzz.conf:");
    Check(params == sim::Params{}, "a refused conf changed the Params");
    return;
  }
  try {
    sim::ValidateParams(params);
  } catch (const sim::ParamsError& e) {
    throw FuzzFinding(std::string("accepted conf fails ValidateParams: ") + e.what());
  }
  sim::Params again;
  sim::ApplyConf(sim::ParamsToConf(params), "listing", &again);
  Check(again == params, "the listing of an accepted conf does not read back to the same Params");
}

}  // namespace stormer::fuzz
