// libFuzzer target: the analysis options (the analysis: block) through gs::fuzz::options_input
// (harness.hpp; .ci/fuzz).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    gs::fuzz::options_input(data, size);
    return 0;
}
