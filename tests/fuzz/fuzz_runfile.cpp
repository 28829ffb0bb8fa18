// libFuzzer target: the run-file readers (show, export, analyze, XDMF) through
// gs::fuzz::runfile_input (harness.hpp; .ci/fuzz).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    gs::fuzz::runfile_input(data, size);
    return 0;
}
