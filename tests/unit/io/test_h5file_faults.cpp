// engine/io/h5file under faults: a write refused by the file system (a file size limit, as a full
// disk: setrlimit(RLIMIT_FSIZE) with SIGXFSZ ignored makes write() fail with EFBIG) throws an
// error naming the file, the object and the system's reason, removes the tmp file, leaves the
// final name untouched, and leaves the library usable (the process does not crash in HDF5's exit
// handler either: this test binary exits normally afterwards); and a reader refuses a dataset
// whose declared extent is beyond what it may allocate, naming the file and the dataset.
#include "../analysis/capture.hpp"
#include "engine/io/h5file.hpp"

#include <catch2/catch.hpp>

#include <hdf5.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using gs::engine::io::RunFileReader;
using gs::engine::io::RunFileWriter;

namespace {

// A scratch folder for this file's tests (the shared helper of tests/unit/analysis/capture.hpp).
struct ScratchDir : gs::analysis::test::ScratchDir {
    ScratchDir()
        : gs::analysis::test::ScratchDir("gs_h5fault") {}
};

/// A file size limit for this process while it lives, with SIGXFSZ ignored, so that a write past
/// it fails with EFBIG as a write to a full disk fails with ENOSPC.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        REQUIRE(::getrlimit(RLIMIT_FSIZE, &old_) == 0);
        old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
        rlimit lim = old_;
        lim.rlim_cur = bytes;
        REQUIRE(::setrlimit(RLIMIT_FSIZE, &lim) == 0);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &old_);
        ::signal(SIGXFSZ, old_handler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  private:
    rlimit old_{};
    sighandler_t old_handler_ = SIG_DFL;
};

/// 200000 doubles that deflate cannot shrink much (a linear congruential sequence): 1.6 MB.
std::vector<double> noise() {
    std::vector<double> v(200000);
    std::uint64_t x = 88172645463325252ULL;
    for (double& d : v) {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        d = static_cast<double>(x >> 11);
    }
    return v;
}

} // namespace

TEST_CASE("h5file: a write refused by the file system fails cleanly, naming the file",
          "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("run.h5");
    const std::vector<double> v = noise();
    {
        RunFileWriter old(path); // a complete file already under the final name
        old.write("/old", std::vector<double>{1, 2, 3}, {});
        old.commit();
    }
    const std::string before = [&] {
        const RunFileReader r(path);
        return r.has("/old") ? std::string("old") : std::string();
    }();
    REQUIRE(before == "old");
    {
        const FileSizeLimit limit(256 * 1024); // far below the 1.6 MB dataset
        std::string message;
        try {
            RunFileWriter w(path);
            w.write("/noise", v, {});
            w.write("/noise2", v, {});
            w.commit();
        } catch (const std::runtime_error& e) {
            message = e.what();
        }
        INFO(message);
        CHECK_THAT(message, Contains(path + ".tmp") && Contains("File too large"));
        CHECK_THAT(message, Contains("/noise"));
        CHECK_FALSE(fs::exists(path + ".tmp")); // removed by the writer's destructor
    }
    // The final name still holds the earlier complete file.
    {
        const RunFileReader r(path);
        CHECK(r.has("/old"));
        CHECK_FALSE(r.has("/noise"));
    }
    // The library goes on working: the same data written without the limit.
    {
        RunFileWriter w(path);
        w.write("/noise", v, {});
        w.commit();
    }
    const RunFileReader r(path);
    CHECK(r.read_doubles("/noise") == v);
}

TEST_CASE("h5file: a dataset declaring more elements than a read may allocate is refused",
          "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("huge.h5");
    { // the first HDF5 call of the process goes through h5file (its set-up before the library's)
        RunFileWriter first(dir.file("first.h5"));
    }
    {
        // 2^50 doubles (8 PB), chunked and never written: HDF5 stores no data for it, so the
        // file is small, but a reader trusting the extent would try to allocate it all.
        const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        REQUIRE(f >= 0);
        const hsize_t dims[1] = {hsize_t{1} << 50};
        const hsize_t chunk[1] = {1024};
        const hid_t space = H5Screate_simple(1, dims, nullptr);
        const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_chunk(dcpl, 1, chunk);
        const hid_t d =
            H5Dcreate2(f, "/big", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
        REQUIRE(d >= 0);
        H5Dclose(d);
        H5Pclose(dcpl);
        H5Sclose(space);
        H5Fclose(f);
    }
    REQUIRE(fs::file_size(path) < 100000);
    const RunFileReader r(path);
    CHECK(r.info("/big").dims == std::vector<std::size_t>{std::size_t{1} << 50});
    CHECK_THROWS_WITH(r.read_doubles("/big"), Contains(path) && Contains("dataset '/big'") &&
                                                  Contains("declares 1125899906842624 elements"));
    CHECK_THROWS_WITH(r.read_int64("/big"), Contains("dataset '/big'"));
}
