// Every committed fuzz input (tests/fuzz/corpus/<target>/: the seeds, and regressions/<target>/:
// inputs that once crashed a reader or broke its contract) run through the fuzz harnesses in the
// ordinary build: each must be accepted or rejected with gs::InputError, never crash. The
// libFuzzer targets themselves are built and run by .ci/fuzz (docs/validation.md#fuzzing).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../fuzz/harness.hpp"

namespace fs = std::filesystem;

namespace {

using Harness = void (*)(const std::uint8_t*, std::size_t);

std::vector<fs::path> inputs(const std::string& target) {
    std::vector<fs::path> out;
    for (const char* kind : {"corpus", "regressions"}) {
        const fs::path d = fs::path(GS_SOURCE_DIR) / "tests" / "fuzz" / kind / target;
        std::error_code ec;
        if (!fs::is_directory(d, ec)) continue;
        for (const auto& e : fs::directory_iterator(d))
            if (e.is_regular_file()) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::size_t run_all(const std::string& target, Harness h) {
    const std::vector<fs::path> files = inputs(target);
    for (const fs::path& p : files) {
        std::ifstream in(p, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in),
                                std::istreambuf_iterator<char>()};
        INFO(p.string());
        h(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    return files.size();
}

} // namespace

TEST_CASE("fuzz corpus: scene parser inputs", "[fuzz]") {
    CHECK(run_all("scene", gs::fuzz::scene_input) >= 5);
}

TEST_CASE("fuzz corpus: sweep parser inputs", "[fuzz]") {
    CHECK(run_all("sweep", gs::fuzz::sweep_input) >= 5);
}

TEST_CASE("fuzz corpus: analysis options inputs", "[fuzz]") {
    CHECK(run_all("options", gs::fuzz::options_input) >= 3);
}

TEST_CASE("fuzz corpus: run-file reader inputs", "[fuzz]") {
    CHECK(run_all("runfile", gs::fuzz::runfile_input) >= 3);
}
