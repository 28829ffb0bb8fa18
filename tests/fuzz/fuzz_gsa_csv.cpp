// libFuzzer target: the design and response CSV files of `study gsa` through
// gs::fuzz::gsa_csv_input (harness.hpp; .ci/fuzz).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    gs::fuzz::gsa_csv_input(data, size);
    return 0;
}
