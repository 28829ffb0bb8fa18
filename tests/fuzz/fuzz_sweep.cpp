// libFuzzer target: the sweep parser and design expansion through gs::fuzz::sweep_input
// (harness.hpp; .ci/fuzz).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    gs::fuzz::sweep_input(data, size);
    return 0;
}
