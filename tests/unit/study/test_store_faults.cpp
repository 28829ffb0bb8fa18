// study/exec/store under faults: write_file_atomic refused by the file system (a file size limit
// with SIGXFSZ ignored: write() fails with EFBIG as on a full disk with ENOSPC) throws naming the
// tmp file and the cause, leaves no tmp file and the earlier file as it was; ensure_output_folder
// refuses a folder that cannot be created (a path below a regular file) or is a file, naming it,
// as an InputError (exit status 2).
#include "../analysis/capture.hpp"
#include "study/exec/store.hpp"

#include "engine/core/errors.hpp"

#include <catch2/catch.hpp>

#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A scratch folder for this file's tests (the shared helper of tests/unit/analysis/capture.hpp).
struct ScratchDir : gs::analysis::test::ScratchDir {
    ScratchDir()
        : gs::analysis::test::ScratchDir("gs_storefault") {}
};

std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

TEST_CASE("store: an atomic write refused by the file system leaves the old file", "[study]") {
    ScratchDir dir;
    const std::string path = dir.file("index.csv");
    gs::study::write_file_atomic(path, "old\n");
    rlimit old{};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
    const sighandler_t handler = ::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old;
    lim.rlim_cur = 4096;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &lim) == 0);
    std::string message;
    try {
        gs::study::write_file_atomic(path, std::string(100000, 'x')); // 100 kB > 4 kB
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    ::signal(SIGXFSZ, handler);
    CHECK_THAT(message, Contains(path + ".tmp.") && Contains("File too large"));
    CHECK(slurp(path) == "old\n");
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) {
        (void)e;
        ++files;
    }
    CHECK(files == 1); // no tmp file left
}

TEST_CASE("store: an output folder that cannot be made is an InputError naming it", "[study]") {
    ScratchDir dir;
    gs::study::write_file_atomic(dir.file("plain"), "x");
    CHECK_THROWS_AS(gs::study::ensure_output_folder(dir.file("plain/sub"), "--out X"),
                    gs::InputError);
    CHECK_THROWS_WITH(gs::study::ensure_output_folder(dir.file("plain/sub"), "--out X"),
                      Contains("--out X: cannot create the output folder '" +
                               dir.file("plain/sub") + "': Not a directory"));
    CHECK_THROWS_WITH(
        gs::study::ensure_output_folder(dir.file("plain"), "--out Y"),
        Contains("--out Y: output folder '" + dir.file("plain") + "' exists and is not a folder"));
    gs::study::ensure_output_folder(dir.file("a/b/c"), "--out Z"); // made, parents too
    CHECK(fs::is_directory(dir.file("a/b/c")));
    gs::study::ensure_output_folder(dir.file("a/b/c"), "--out Z"); // there already: fine
}
