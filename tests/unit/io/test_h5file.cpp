// Unit tests of the HDF5 run-file layer (engine/io/h5file.hpp): round trips of every type,
// atomic commit by rename, removal of uncommitted files, byte-identical output, error messages.
#include "engine/io/h5file.hpp"

#include "engine/core/errors.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using gs::engine::io::RunFileReader;
using gs::engine::io::RunFileWriter;

namespace {

// A fresh directory under /tmp, removed with its contents at the end of the test.
class ScratchDir {
  public:
    ScratchDir() {
        std::string pattern = (fs::temp_directory_path() / "gs_h5file_XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    fs::path path_;
};

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Captures what is written to file descriptor 2 while it lives.
class StderrCapture {
  public:
    explicit StderrCapture(const std::string& path)
        : path_(path) {
        saved_ = ::dup(2);
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ::dup2(fd, 2);
        ::close(fd);
    }
    ~StderrCapture() { restore(); }
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;

    std::string finish() {
        restore();
        return file_bytes(path_);
    }

  private:
    void restore() {
        if (saved_ < 0) return;
        ::dup2(saved_, 2);
        ::close(saved_);
        saved_ = -1;
    }
    std::string path_;
    int saved_ = -1;
};

const std::string yaml_text = "# scene\n"
                              "container:\n"
                              "  width: 100.0   # cm\n"
                              "  wall_height: 40\n"
                              "grains: {count: 1000, radius: [0.5, 0.6]}\n"
                              "name: \"Körner — ü\"\n";

// A small run file exercising every kind of object.
void write_sample(RunFileWriter& w) {
    w.create_group("/parameters");
    w.write_string("/parameters/scene", yaml_text);
    w.attr("/parameters", "gamma_n", 500.0);
    w.attr("/parameters", "seed", std::int64_t{42});
    const std::vector<double> ux = {0.0, 1.5, -2.25, 3.0, 1e-300, -7.0};
    w.write("/fields/displacement/ux", ux, {2, 3});
    const std::vector<std::int32_t> samples = {1, 2, 3, 4};
    w.write("/fields/displacement/samples", samples, {4});
    const std::vector<double> cell = {2.0, 2.0};
    w.attr("/fields/displacement", "cell", cell);
    w.attr("/", "completion", std::string("complete"));
}

} // namespace

TEST_CASE("h5file: round trip of datasets, strings, attributes and groups", "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("run.h5");
    const std::vector<double> d1 = {1.0, -2.5, 3.25, 1e300, -0.0};
    std::vector<double> d3(2 * 3 * 4);
    for (std::size_t i = 0; i < d3.size(); ++i)
        d3[i] = 0.5 * static_cast<double>(i) - 3.0;
    std::vector<double> big(3 * 5000); // chunked + compressed
    for (std::size_t i = 0; i < big.size(); ++i)
        big[i] = static_cast<double>(i % 97) * 0.125;
    const std::vector<std::int64_t> i64 = {std::int64_t{1} << 40, -3, 0, 9'000'000'000'000'000'000};
    const std::vector<std::int32_t> i32 = {-7, 2'000'000'000, 0, 1, 2, 3};
    const std::vector<double> arr = {0.1, 0.2, 0.3};
    {
        RunFileWriter w(path);
        w.create_group("/a/b/c");
        w.create_group("/a/b"); // existing: no-op
        w.write("/a/d1", d1, {});
        w.write("/a/b/d3", d3, {2, 3, 4});
        w.write("/big", big, {3, 5000});
        w.write("/ints/i64", i64, {4});
        w.write("/ints/i32", i32, {2, 3});
        w.write("/empty", std::span<const double>(), {0});
        w.write_string("/parameters/scene", yaml_text);
        w.write_string("/parameters/blank", "");
        w.attr("/a", "x", 2.5);
        w.attr("/a", "n", std::int64_t{-12});
        w.attr("/a/b/d3", "unit", std::string("cm"));
        w.attr("/a/b/d3", "origin", std::span<const double>(arr));
        w.attr("/", "version", std::string("0.1.0"));
        w.attr("/a", "x", 3.5); // replaces
        w.attr("/a", "none", std::span<const double>());
        w.commit();
    }
    RunFileReader r(path);
    CHECK(r.path() == path);

    std::vector<std::size_t> dims;
    CHECK(r.read_doubles("/a/d1", &dims) == d1);
    CHECK(dims == std::vector<std::size_t>{5});
    CHECK(r.read_doubles("a/b/d3", &dims) == d3);
    CHECK(dims == std::vector<std::size_t>{2, 3, 4});
    CHECK(r.read_doubles("/big", &dims) == big);
    CHECK(dims == std::vector<std::size_t>{3, 5000});
    CHECK(r.read_int64("/ints/i64", &dims) == i64);
    CHECK(dims == std::vector<std::size_t>{4});
    CHECK(r.read_int64("/ints/i32", &dims) == std::vector<std::int64_t>(i32.begin(), i32.end()));
    CHECK(dims == std::vector<std::size_t>{2, 3});
    CHECK(r.read_doubles("/ints/i32") == std::vector<double>(i32.begin(), i32.end()));
    CHECK(r.read_doubles("/empty", &dims).empty());
    CHECK(dims == std::vector<std::size_t>{0});
    CHECK_THROWS_WITH(r.read_int64("/a/d1"), Contains("/a/d1") && Contains("integer"));

    CHECK(r.read_string("/parameters/scene") == yaml_text);
    CHECK(r.read_string("/parameters/blank").empty());
    CHECK_THROWS_WITH(r.read_string("/a/d1"), Contains("/a/d1"));
    CHECK_THROWS_WITH(r.read_doubles("/parameters/scene"), Contains("/parameters/scene"));

    CHECK(r.attr_double("/a", "x") == 3.5);
    CHECK(r.attr_int("/a", "n") == -12);
    CHECK(r.attr_double("/a", "n") == -12.0);
    CHECK(r.attr_string("/a/b/d3", "unit") == "cm");
    CHECK(r.attr_doubles("/a/b/d3", "origin") == arr);
    CHECK(r.attr_doubles("/a", "x") == std::vector<double>{3.5});
    CHECK(r.attr_doubles("/a", "none").empty());
    CHECK(r.attr_string("/", "version") == "0.1.0");
    CHECK(r.has_attr("/a", "x"));
    CHECK_FALSE(r.has_attr("/a", "y"));
    CHECK_FALSE(r.has_attr("/nope/deeper", "x"));
    CHECK_THROWS_WITH(r.attr_int("/a", "x"), Contains("'x'") && Contains("/a"));
    CHECK_THROWS_WITH(r.attr_double("/a", "y"), Contains("'y'") && Contains("/a"));
    CHECK_THROWS_WITH(r.attr_double("/a/b/d3", "origin"), Contains("origin"));

    CHECK(r.has("/"));
    CHECK(r.has("/a/b/c"));
    CHECK(r.has("a/b/c/"));
    CHECK(r.has("/a/b/d3"));
    CHECK_FALSE(r.has("/a/b/x"));
    CHECK_FALSE(r.has("/x/y/z"));
    CHECK_FALSE(r.has("/a/d1/inside")); // below a dataset

    CHECK(r.list("/") == std::vector<std::string>{"a", "big", "empty", "ints", "parameters"});
    CHECK(r.list("/a") == std::vector<std::string>{"b", "d1"});
    CHECK(r.list("/a/b") == std::vector<std::string>{"c", "d3"});
    CHECK(r.list("/a/b/c").empty());
    CHECK_THROWS_WITH(r.list("/nope"), Contains("/nope"));
    CHECK_THROWS_WITH(r.list("/a/d1"), Contains("/a/d1"));
}

TEST_CASE("h5file: writer errors name the file and the object", "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("run.h5");
    RunFileWriter w(path);
    const std::vector<double> v = {1.0, 2.0, 3.0};
    CHECK_THROWS_WITH(w.write("/v", v, {2, 2}), Contains("/v") && Contains(path));
    w.write("/v", v, {3});
    CHECK_THROWS_WITH(w.write("/v", v, {3}), Contains("/v") && Contains("exists"));
    CHECK_THROWS_WITH(w.write("/v/w", v, {3}), Contains("/v") && Contains("not a group"));
    CHECK_THROWS_WITH(w.create_group("/v"), Contains("/v"));
    CHECK_THROWS_WITH(w.attr("/missing", "x", 1.0), Contains("/missing") && Contains(path));
    CHECK_THROWS_WITH(w.write_string("/s", std::string("a\0b", 3)), Contains("/s"));
    w.commit();
    CHECK_THROWS_WITH(w.write("/u", v, {3}), Contains("closed"));
    CHECK_THROWS_WITH(w.commit(), Contains("closed"));
    CHECK_THROWS_AS(RunFileWriter(dir.file("no/such/dir/run.h5")), std::runtime_error);
}

TEST_CASE("h5file: a writer destroyed without commit leaves no file", "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("run.h5");
    {
        RunFileWriter w(path);
        write_sample(w);
        CHECK(w.tmp_path() == path + ".tmp");
        CHECK(fs::exists(w.tmp_path()));
    }
    CHECK_FALSE(fs::exists(path));
    CHECK_FALSE(fs::exists(path + ".tmp"));

    // The same on an exception thrown mid-run.
    try {
        RunFileWriter w(path);
        write_sample(w);
        throw std::runtime_error("guard stop");
    } catch (const std::runtime_error&) {
    }
    CHECK_FALSE(fs::exists(path));
    CHECK_FALSE(fs::exists(path + ".tmp"));
    CHECK(fs::is_empty(fs::path(path).parent_path()));
}

TEST_CASE("h5file: commit renames the tmp file", "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("run.h5");
    SECTION("to the final path") {
        RunFileWriter w(path);
        write_sample(w);
        CHECK(fs::exists(path + ".tmp"));
        CHECK_FALSE(fs::exists(path));
        w.commit();
        CHECK(fs::exists(path));
        CHECK_FALSE(fs::exists(path + ".tmp"));
    }
    SECTION("to an alternative path") {
        const std::string alt = dir.file("run.failed.h5");
        {
            RunFileWriter w(path);
            write_sample(w);
            w.commit(alt);
        }
        CHECK(fs::exists(alt));
        CHECK_FALSE(fs::exists(path));
        CHECK_FALSE(fs::exists(path + ".tmp"));
        CHECK(RunFileReader(alt).attr_string("/", "completion") == "complete");
    }
    SECTION("after the before-rename step, which sees the closed tmp file and no final file") {
        std::string seen_tmp, seen_target;
        bool readable = false, final_absent = false;
        {
            RunFileWriter w(path);
            write_sample(w);
            w.commit("", [&](const std::string& tmp, const std::string& target) {
                seen_tmp = tmp;
                seen_target = target;
                final_absent = !fs::exists(target);
                readable = RunFileReader(tmp).attr_string("/", "completion") == "complete";
            });
        }
        CHECK(seen_tmp == path + ".tmp");
        CHECK(seen_target == path);
        CHECK(final_absent);
        CHECK(readable);
        CHECK(fs::exists(path));
    }
    SECTION("not at all if the before-rename step throws (the tmp file is removed)") {
        {
            RunFileWriter w(path);
            write_sample(w);
            CHECK_THROWS_WITH(w.commit("",
                                       [](const std::string&, const std::string&) {
                                           throw std::runtime_error("sidecar failed");
                                       }),
                              Contains("sidecar failed"));
        }
        CHECK_FALSE(fs::exists(path));
        CHECK_FALSE(fs::exists(path + ".tmp"));
    }
}

TEST_CASE("h5file: the same data give byte-identical files", "[io][h5file]") {
    ScratchDir dir;
    const std::string first = dir.file("first.h5");
    const std::string second = dir.file("second.h5");
    {
        RunFileWriter w(first);
        write_sample(w);
        w.commit();
    }
    // Straddle a second boundary: tracked object times would differ.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    {
        RunFileWriter w(second);
        write_sample(w);
        w.commit();
    }
    const std::string a = file_bytes(first);
    CHECK_FALSE(a.empty());
    CHECK(a == file_bytes(second));
}

TEST_CASE("h5file: reading a missing or non-HDF5 file throws InputError", "[io][h5file]") {
    ScratchDir dir;
    const std::string missing = dir.file("missing.h5");
    CHECK_THROWS_AS(RunFileReader(missing), gs::InputError);
    CHECK_THROWS_WITH(RunFileReader(missing), Contains(missing));

    const std::string text = dir.file("not.h5");
    std::ofstream(text) << "this is not an HDF5 file\n";
    CHECK_THROWS_AS(RunFileReader(text), gs::InputError);
    CHECK_THROWS_WITH(RunFileReader(text), Contains(text));

    const std::string empty = dir.file("empty.h5");
    std::ofstream{empty};
    CHECK_THROWS_AS(RunFileReader(empty), gs::InputError);
    CHECK_THROWS_AS(RunFileReader(dir.file("")), gs::InputError); // a directory
}

TEST_CASE("h5file: reading a missing object names it, HDF5 prints nothing", "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("run.h5");
    {
        RunFileWriter w(path);
        write_sample(w);
        w.commit();
    }
    RunFileReader r(path);
    StderrCapture capture(dir.file("stderr.txt"));
    CHECK_THROWS_WITH(r.read_doubles("/fields/nope"), Contains("/fields/nope") && Contains(path));
    CHECK_THROWS_WITH(r.read_int64("/x/y/z"), Contains("/x/y/z"));
    CHECK_THROWS_WITH(r.read_string("/parameters/none"), Contains("/parameters/none"));
    CHECK_THROWS_WITH(r.attr_double("/nope", "gamma_n"), Contains("/nope"));
    CHECK_THROWS_AS(RunFileReader(dir.file("missing.h5")), gs::InputError);
    CHECK_THROWS_AS(RunFileWriter(dir.file("no/dir/run.h5")), std::runtime_error);
    CHECK(capture.finish().empty());
}

TEST_CASE("h5file: an existing final file is replaced only at commit", "[io][h5file]") {
    ScratchDir dir;
    const std::string path = dir.file("run.h5");
    const auto write_value = [&](double value, bool commit) {
        RunFileWriter w(path);
        const std::vector<double> v = {value};
        w.write("/value", v, {1});
        if (commit) w.commit();
    };
    write_value(1.0, true);
    const std::string before = file_bytes(path);
    {
        RunFileWriter w(path);
        const std::vector<double> v = {2.0};
        w.write("/value", v, {1});
        CHECK(file_bytes(path) == before);
        CHECK(RunFileReader(path).read_doubles("/value") == std::vector<double>{1.0});
    }
    CHECK(file_bytes(path) == before); // abandoned writer: old file intact
    write_value(3.0, true);
    CHECK(RunFileReader(path).read_doubles("/value") == std::vector<double>{3.0});
    CHECK_FALSE(fs::exists(path + ".tmp"));
}
