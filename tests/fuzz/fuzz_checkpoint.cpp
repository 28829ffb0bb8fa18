// libFuzzer target: the checkpoint reader (read_checkpoint, StateReader under the run's limits)
// through gs::fuzz::ckpt::checkpoint_input (checkpoint_harness.hpp; .ci/fuzz).
#include "checkpoint_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    gs::fuzz::ckpt::checkpoint_input(data, size);
    return 0;
}
