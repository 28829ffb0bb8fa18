// The committed fuzz inputs of `study gsa`'s CSV tables (tests/fuzz/corpus/gsa_csv/ and
// regressions/gsa_csv/) through the fuzz harness in the ordinary build: each is accepted or
// refused with gs::InputError, never a crash or another exception (tests/fuzz/fuzz_gsa_csv.cpp
// runs the same harness under libFuzzer in .ci/fuzz).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../../fuzz/harness.hpp"

namespace fs = std::filesystem;

TEST_CASE("fuzz corpus: study gsa CSV inputs", "[fuzz][gsa]") {
    std::size_t n = 0;
    for (const char* kind : {"corpus", "regressions"}) {
        const fs::path d = fs::path(GS_SOURCE_DIR) / "tests" / "fuzz" / kind / "gsa_csv";
        std::error_code ec;
        if (!fs::is_directory(d, ec)) continue;
        for (const auto& e : fs::directory_iterator(d)) {
            if (!e.is_regular_file()) continue;
            std::ifstream in(e.path(), std::ios::binary);
            const std::string bytes{std::istreambuf_iterator<char>(in),
                                    std::istreambuf_iterator<char>()};
            INFO(e.path().string());
            gs::fuzz::gsa_csv_input(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                    bytes.size());
            ++n;
        }
    }
    CHECK(n >= 8);
}
