// libFuzzer target: the scene parser (parse_scene) through gs::fuzz::scene_input (harness.hpp;
// .ci/fuzz).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    gs::fuzz::scene_input(data, size);
    return 0;
}
